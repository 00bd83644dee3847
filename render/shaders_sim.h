// GLSL for the `sim` style: the look of a physics viewer. Flat-shaded primitives (face
// normals from screen-space derivatives), one headlight-ish directional light, checker floor.
#pragma once

namespace grove::render::shaders {

inline constexpr const char* kSimFS = R"GLSL(#version 330 core
uniform vec4 uColor;
uniform vec3 uEye;
uniform int uFloor;
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLight;
out vec4 oColor;
void main() {
  vec3 base = uColor.rgb;
  vec3 n;
  if (uFloor != 0) {
    vec2 c = floor(vWorld.xy / 0.5);
    float check = mod(c.x + c.y, 2.0);
    base = mix(vec3(0.20, 0.30, 0.40), vec3(0.12, 0.20, 0.28), check);
    n = vec3(0.0, 0.0, 1.0);
  } else {
    n = normalize(cross(dFdx(vWorld), dFdy(vWorld)));
  }
  vec3 L = normalize(vec3(0.3, 0.4, 0.85));
  vec3 V = normalize(uEye - vWorld);
  if (dot(n, V) < 0.0) n = -n;
  float diff = max(dot(n, L), 0.0);
  float head = max(dot(n, V), 0.0);
  vec3 col = base * (0.25 + 0.45 * diff + 0.35 * head);
  if (uFloor != 0) {
    float fog = clamp(length(vWorld - uEye) / 30.0, 0.0, 1.0);
    col = mix(col, vec3(0.55, 0.65, 0.75), fog);
  }
  oColor = vec4(col, 1.0);
}
)GLSL";

inline constexpr const char* kSimBackdropFS = R"GLSL(#version 330 core
uniform vec2 uOrigin;    // the tile's lower-left corner in the target (batch atlases)
uniform vec2 uViewport;
out vec4 oColor;
void main() {
  float t = (gl_FragCoord.y - uOrigin.y) / uViewport.y;
  oColor = vec4(mix(vec3(0.55, 0.65, 0.75), vec3(0.30, 0.42, 0.58), t), 1.0);
}
)GLSL";

}  // namespace grove::render::shaders
