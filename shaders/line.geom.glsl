#version 330 core
// One segment -> a quad `width` pixels wide in screen space, lengthened by half the width at
// both ends so consecutive segments of a strip meet without gaps. Core profile lines are one
// pixel wide at most; this keeps trails readable at any distance.

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec4 v_colour[];
in float v_width[];

uniform vec2 u_viewport;  // target size, pixels

out vec4 g_colour;

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  // A segment reaching behind the camera: clip it at the near side (w small but positive).
  const float kNear = 1e-4;
  if (a.w < kNear && b.w < kNear) return;
  if (a.w < kNear) a = mix(a, b, (kNear - a.w) / (b.w - a.w));
  if (b.w < kNear) b = mix(b, a, (kNear - b.w) / (a.w - b.w));
  vec2 half_ = 0.5 * u_viewport;
  vec2 sa = a.xy / a.w * half_;
  vec2 sb = b.xy / b.w * half_;
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-dir.y, dir.x);
  vec2 offA = 0.5 * v_width[0] * (n - dir) / half_ * a.w;
  vec2 offA2 = 0.5 * v_width[0] * (-n - dir) / half_ * a.w;
  vec2 offB = 0.5 * v_width[1] * (n + dir) / half_ * b.w;
  vec2 offB2 = 0.5 * v_width[1] * (-n + dir) / half_ * b.w;
  g_colour = v_colour[0];
  gl_Position = vec4(a.xy + offA, a.zw);
  EmitVertex();
  gl_Position = vec4(a.xy + offA2, a.zw);
  EmitVertex();
  g_colour = v_colour[1];
  gl_Position = vec4(b.xy + offB, b.zw);
  EmitVertex();
  gl_Position = vec4(b.xy + offB2, b.zw);
  EmitVertex();
  EndPrimitive();
}
