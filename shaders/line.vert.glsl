#version 330 core
// Lines (trails, contact markers) as screen-space quads `width` pixels wide: every segment is
// two triangles whose six vertices each carry both endpoints; the vertex moves off its own end
// sideways and lengthwise by half the width, so consecutive segments of a strip meet without
// gaps. (Core profile lines are one pixel wide at most; a geometry shader does the same but
// costs llvmpipe several microseconds a segment.)

layout(location = 0) in vec3 a_position;  // this vertex's end of the segment, world, metres
layout(location = 1) in vec3 a_other;     // the segment's other end
layout(location = 2) in vec2 a_corner;    // x: side (-1 or +1); y: -1 at the first end, +1 at the second
layout(location = 3) in vec4 a_colour;    // linear RGBA
layout(location = 4) in float a_width;    // pixels

uniform mat4 u_viewProj;
uniform vec2 u_viewport;  // target size, pixels

out vec4 v_colour;

void main() {
  v_colour = a_colour;
  vec4 c = u_viewProj * vec4(a_position, 1.0);
  vec4 o = u_viewProj * vec4(a_other, 1.0);
  // An end behind the camera moves along the segment to just in front of it; a segment wholly
  // behind it collapses outside the view.
  const float kNear = 1e-4;
  if (c.w < kNear && o.w < kNear) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  if (c.w < kNear) c = mix(c, o, (kNear - c.w) / (o.w - c.w));
  if (o.w < kNear) o = mix(o, c, (kNear - o.w) / (c.w - o.w));
  vec2 half_ = 0.5 * u_viewport;
  vec2 sc = c.xy / c.w * half_;
  vec2 so = o.xy / o.w * half_;
  vec2 d = (so - sc) * -a_corner.y;  // first end to second end
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-dir.y, dir.x);
  vec2 offset = 0.5 * a_width * (a_corner.x * n + a_corner.y * dir);
  gl_Position = vec4(c.xy + offset / half_ * c.w, c.zw);
}
