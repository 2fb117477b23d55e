#version 330 core
// Lines (trails, contact markers): world points to clip space; line.geom.glsl widens each
// segment into a screen-space quad.

layout(location = 0) in vec3 a_position;  // world, metres
layout(location = 1) in vec4 a_colour;    // linear RGBA
layout(location = 2) in float a_width;    // pixels

uniform mat4 u_viewProj;

out vec4 v_colour;
out float v_width;

void main() {
  v_colour = a_colour;
  v_width = a_width;
  gl_Position = u_viewProj * vec4(a_position, 1.0);
}
