// GLSL for the `studio` style: soft materials under three-point lighting (key with a PCF
// shadow map, cool fill, rim from behind), a neutral backdrop the floor fades into, linear
// lighting with a gamma-encoded output. Anti-aliasing comes from the multisampled target.
#pragma once

namespace grove::render::shaders {

// The backdrop colour as a function of the pixel, shared by the backdrop and the floor fade.
#define GROVE_STUDIO_BACKDROP                                                     \
  "vec3 backdrop(vec2 frag, vec2 vp) {\n"                                         \
  "  vec2 uv = frag / vp;\n"                                                      \
  "  float v = 1.0 - 0.35 * length((uv - vec2(0.5, 0.55)) * vec2(1.0, 1.2));\n"   \
  "  return mix(vec3(0.36, 0.37, 0.39), vec3(0.62, 0.62, 0.63), uv.y) * v;\n"      \
  "}\n"

inline constexpr const char* kStudioFS =
    "#version 330 core\n" GROVE_STUDIO_BACKDROP R"GLSL(
uniform vec4 uColor;
uniform vec3 uEye;
uniform int uFloor;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform vec3 uRimDir;
uniform vec3 uCenter;
uniform vec2 uOrigin;    // the tile's lower-left corner in the target (batch atlases)
uniform vec2 uViewport;
uniform float uFloorFade;
uniform sampler2DShadow uShadow;
uniform int uShadowOn;     // 0: no shadow pass this frame (everything lit)
uniform int uShadowTaps;   // 3: 3x3 taps, 1: one
uniform float uShadowTexel;
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLight;
out vec4 oColor;

float shadow_at(vec3 n) {
  if (uShadowOn == 0) return 1.0;
  vec3 p = vLight.xyz / vLight.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  float bias = 0.0015 + 0.002 * (1.0 - max(dot(n, uKeyDir), 0.0));
  // One hardware-filtered (bilinear) comparison: the interactive quality.
  if (uShadowTaps < 3) return texture(uShadow, vec3(p.xy, p.z - bias));
  float s = 0.0;
  // 3x3 taps of the hardware-filtered (bilinear) comparison: a soft 4x4-texel penumbra.
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      s += texture(uShadow, vec3(p.xy + vec2(x, y) * uShadowTexel * 1.5, p.z - bias));
  return s / 9.0;
}

void main() {
  vec3 albedo = pow(uColor.rgb, vec3(2.2));
  vec3 n = normalize(vNormal);
  vec3 V = normalize(uEye - vWorld);
  if (uFloor != 0) {
    n = vec3(0.0, 0.0, 1.0);
    albedo = vec3(0.30);
  }
  float sh = shadow_at(n);
  // Soft diffuse (wrapped Lambert) for the key, plain Lambert for the fill.
  float key = max((dot(n, uKeyDir) + 0.25) / 1.25, 0.0);
  float fill = max(dot(n, uFillDir), 0.0);
  float rim = pow(1.0 - max(dot(n, V), 0.0), 3.0) * max(dot(n, uRimDir) * 0.5 + 0.5, 0.0);
  float hemi = 0.5 + 0.5 * n.z;
  vec3 H = normalize(uKeyDir + V);
  float spec = pow(max(dot(n, H), 0.0), 24.0) * 0.12;
  vec3 col = albedo * (vec3(1.00, 0.96, 0.90) * 1.55 * key * sh +
                       vec3(0.70, 0.78, 0.95) * 0.45 * fill +
                       mix(vec3(0.10, 0.09, 0.08), vec3(0.20, 0.21, 0.24), hemi)) +
             vec3(1.0, 0.97, 0.92) * spec * sh;
  if (uFloor == 0) col += vec3(0.9, 0.95, 1.0) * rim * 0.9;
  col = pow(col, vec3(1.0 / 2.2));
  if (uFloor != 0) {
    // The floor is seen only through its shadow and a gentle falloff into the backdrop.
    vec3 bg = backdrop(gl_FragCoord.xy - uOrigin, uViewport);
    float d = length(vWorld.xy - uCenter.xy);
    float fade = smoothstep(uFloorFade * 0.35, uFloorFade, d);
    vec3 lit = bg * 0.96 * mix(0.45, 1.0, sh);
    col = mix(lit, bg, fade);
  }
  oColor = vec4(col, 1.0);
}
)GLSL";

inline constexpr const char* kStudioBackdropFS =
    "#version 330 core\n" GROVE_STUDIO_BACKDROP R"GLSL(
uniform vec2 uOrigin;
uniform vec2 uViewport;
out vec4 oColor;
void main() { oColor = vec4(backdrop(gl_FragCoord.xy - uOrigin, uViewport), 1.0); }
)GLSL";

#undef GROVE_STUDIO_BACKDROP

}  // namespace grove::render::shaders
