#version 330 core
// Every shape: a unit primitive (or a user mesh) scaled per item, plus a shift along z for the
// capsule's caps so they stay round whatever the segment length.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_shift;  // +1 upper cap, -1 lower cap, 0 otherwise

uniform mat4 u_model;         // rotation + translation, local -> world
uniform vec3 u_scale;         // per-axis size applied in the local frame
uniform vec3 u_shift;         // local offset multiplied by a_shift (capsule: half length on z)
uniform mat3 u_normalMatrix;  // R * inverse(S): normals under non-uniform scale
uniform mat4 u_viewProj;      // camera (or light, in the shadow pass) world -> clip

out vec3 v_worldPos;
out vec3 v_normal;

void main() {
  vec4 world = u_model * vec4(a_position * u_scale + a_shift * u_shift, 1.0);
  v_worldPos = world.xyz;
  v_normal = u_normalMatrix * a_normal;
  gl_Position = u_viewProj * world;
}
