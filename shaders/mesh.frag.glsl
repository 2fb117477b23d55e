#version 330 core
// Blinn-Phong with one shadowed key light, a sky/ground ambient and a weak camera fill.
// Style 1 (ghost) keeps the colour's alpha; style 2 (selected) adds a tint and a bright rim;
// style 3 (flagged) the same in red.

in vec3 v_worldPos;
in vec3 v_normal;

uniform vec4 u_colour;     // linear RGBA
uniform int u_style;       // 0 solid, 1 ghost, 2 selected, 3 flagged
uniform vec3 u_eye;        // world, metres
uniform vec3 u_toLight;    // unit vector towards the key light

out vec4 fragColour;

float shadowFactor(vec3 worldPos, vec3 normal);
vec3 linearToSrgb(vec3 c);

const vec3 kKey = vec3(0.85, 0.83, 0.80);
const vec3 kSky = vec3(0.30, 0.32, 0.36);
const vec3 kGround = vec3(0.12, 0.11, 0.10);
const vec3 kHighlight = vec3(1.0, 0.62, 0.12);
const vec3 kFlag = vec3(1.0, 0.08, 0.06);

void main() {
  vec3 N = normalize(v_normal);
  if (!gl_FrontFacing) N = -N;  // open meshes: light the inside as a surface too
  vec3 V = normalize(u_eye - v_worldPos);
  float ndl = max(dot(N, u_toLight), 0.0);
  float lit = ndl > 0.0 ? shadowFactor(v_worldPos, N) : 0.0;
  vec3 H = normalize(u_toLight + V);
  float spec = pow(max(dot(N, H), 0.0), 48.0) * 0.3;
  vec3 ambient = mix(kGround, kSky, 0.5 + 0.5 * N.z);
  float ndv = max(dot(N, V), 0.0);
  vec3 base = u_colour.rgb;
  vec3 c = base * (ambient + kKey * ndl * lit + 0.12 * ndv) + kKey * spec * lit;
  if (u_style == 2) {
    // A rim that brightens towards the silhouette reads as an outline on curved shapes; the
    // tint marks flat faces seen head-on.
    float rim = pow(1.0 - ndv, 2.0);
    c = mix(c, kHighlight, 0.3) + kHighlight * rim * 0.9;
  } else if (u_style == 3) {
    float rim = pow(1.0 - ndv, 2.0);
    c = mix(c, kFlag, 0.55) + kFlag * rim * 1.2;
  }
  fragColour = vec4(linearToSrgb(c), u_style == 1 ? u_colour.a : 1.0);
}
