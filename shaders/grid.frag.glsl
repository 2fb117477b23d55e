#version 330 core
// Ground plane with minor and major grid lines, receiving the key light's shadow, fading into
// the background with distance from the camera target (alpha-blended over the clear colour).

in vec3 v_worldPos;

uniform float u_step;         // metres between minor lines
uniform vec2 u_fadeCentre;    // world xy
uniform float u_fadeRadius;   // metres where the ground has faded out completely
uniform vec3 u_toLight;

out vec4 fragColour;

float shadowFactor(vec3 worldPos, vec3 normal);
vec3 linearToSrgb(vec3 c);

const vec3 kGroundColour = vec3(0.30, 0.31, 0.33);
const vec3 kMinorColour = vec3(0.16, 0.17, 0.19);
const vec3 kMajorColour = vec3(0.07, 0.07, 0.08);

// Coverage of lines every `step` metres, about one pixel wide whatever the distance; w is the
// change of p / step per pixel (fwidth), shared by both line scales to save derivatives.
float lines(vec2 p, float step, vec2 w) {
  vec2 q = p / step;
  vec2 d = abs(fract(q - 0.5) - 0.5) / w;
  // Lines denser than a few pixels turn to noise: fade them out instead.
  float spacingPixels = 1.0 / max(w.x, w.y);
  float keep = clamp((spacingPixels - 3.0) / 3.0, 0.0, 1.0);
  return (1.0 - min(min(d.x, d.y), 1.0)) * keep;
}

void main() {
  vec3 up = vec3(0.0, 0.0, 1.0);
  float ndl = max(u_toLight.z, 0.0);
  float lit = shadowFactor(v_worldPos, up);
  vec3 c = kGroundColour * (0.45 + 0.55 * ndl * lit);
  vec2 w = max(fwidth(v_worldPos.xy / u_step), vec2(1e-6));
  c = mix(c, kMinorColour * (0.6 + 0.4 * lit), 0.6 * lines(v_worldPos.xy, u_step, w));
  c = mix(c, kMajorColour, 0.8 * lines(v_worldPos.xy, u_step * 10.0, 0.1 * w));
  float r = length(v_worldPos.xy - u_fadeCentre);
  float fade = 1.0 - smoothstep(0.35 * u_fadeRadius, u_fadeRadius, r);
  fragColour = vec4(linearToSrgb(c), fade);
}
