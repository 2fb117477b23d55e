#version 330 core
// Shared by mesh and grid fragment shaders (linked in as a second fragment shader object):
// the key light's shadow lookup and the linear-to-sRGB output transfer. The renderer compiles
// it twice, with LGP_SHADOWS 1 and 0: llvmpipe runs both sides of a branch, so a uniform switch
// would still pay for the shadow-map taps on every pixel.

#ifndef LGP_SHADOWS
#define LGP_SHADOWS 1
#endif
#ifndef LGP_PCF_TAPS
#define LGP_PCF_TAPS 1  // 1 or 4 lookups, each already a 2x2 comparison
#endif

#if LGP_SHADOWS
uniform sampler2DShadow u_shadowMap;
uniform mat4 u_lightViewProj;     // world -> light clip space (orthographic)
uniform float u_shadowTexel;      // 1 / shadow map size
uniform float u_shadowNormalOffset;  // metres to move along the normal before the lookup

// 1 = lit, 0 = in shadow. Each lookup is a hardware 2x2 comparison (GL_LINEAR on a depth
// texture); four of them, half a texel apart, soften the edge further. llvmpipe pays for every
// lookup on every ground pixel, hence one by default.
float shadowFactor(vec3 worldPos, vec3 normal) {
  // Moving along the normal removes acne on surfaces facing the light at grazing angles.
  vec4 p = u_lightViewProj * vec4(worldPos + normal * u_shadowNormalOffset, 1.0);
  vec3 uvz = p.xyz / p.w * 0.5 + 0.5;
  if (uvz.x <= 0.0 || uvz.x >= 1.0 || uvz.y <= 0.0 || uvz.y >= 1.0 || uvz.z >= 1.0) return 1.0;
  float ref = uvz.z - 0.0005;  // constant bias on top of the polygon offset
#if LGP_PCF_TAPS == 4
  float lit = 0.0;
  for (int i = 0; i < 4; ++i) {
    vec2 offset = vec2(float(i & 1), float(i >> 1)) - 0.5;
    lit += texture(u_shadowMap, vec3(uvz.xy + offset * u_shadowTexel, ref));
  }
  return 0.25 * lit;
#else
  return texture(u_shadowMap, vec3(uvz.xy, ref));
#endif
}

#else
float shadowFactor(vec3 worldPos, vec3 normal) { return 1.0; }
#endif

// Exact sRGB encoding: shading is done in linear light, the framebuffer stores sRGB bytes.
vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
