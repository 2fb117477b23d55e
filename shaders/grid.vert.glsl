#version 330 core
// The ground at z = 0, drawn as rectangles (see Renderer: only the one under the scene looks up
// the shadow map).

layout(location = 0) in vec3 a_position;  // unit square corners, (0 or 1, 0 or 1, 0)

uniform vec4 u_rect;  // world xy: (min x, min y, max x, max y), metres
uniform mat4 u_viewProj;

out vec3 v_worldPos;

void main() {
  // mix() at 0 and 1 returns the corners exactly, so neighbouring rectangles share edges.
  v_worldPos = vec3(mix(u_rect.xy, u_rect.zw, a_position.xy), 0.0);
  gl_Position = u_viewProj * vec4(v_worldPos, 1.0);
}
