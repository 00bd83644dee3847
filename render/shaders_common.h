// GLSL 330 core shared by both styles: the mesh vertex shader (rigid, capsule and skinned),
// the shadow depth pass, solid-colour overlays and text quads.
#pragma once

namespace grove::render::shaders {

// Vertex layout: 0 position, 1 normal, 2 bone indices (vec4), 3 bone weights (vec4).
// uCapsule.x > 0: the unit capsule mesh is stretched to radius x, half length y.
inline constexpr const char* kMeshVS = R"GLSL(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aJoints;
layout(location = 3) in vec4 aWeights;
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
uniform vec2 uCapsule;
uniform int uSkinned;
uniform mat4 uBones[16];
out vec3 vWorld;
out vec3 vNormal;
out vec4 vLight;
void main() {
  vec3 p = aPos;
  vec3 n = aNormal;
  mat4 M = uModel;
  if (uCapsule.x > 0.0) p = vec3(p.xy * uCapsule.x, p.z * uCapsule.x + sign(p.z) * uCapsule.y);
  if (uSkinned != 0) {
    M = aWeights.x * uBones[int(aJoints.x)] + aWeights.y * uBones[int(aJoints.y)] +
        aWeights.z * uBones[int(aJoints.z)] + aWeights.w * uBones[int(aJoints.w)];
  }
  vec4 w = M * vec4(p, 1.0);
  vWorld = w.xyz;
  vNormal = mat3(M) * n;  // non-uniform scales only on boxes/cylinders (flat or near enough)
  vLight = uLightViewProj * w;
  gl_Position = uViewProj * w;
}
)GLSL";

inline constexpr const char* kDepthFS = R"GLSL(#version 330 core
void main() {}
)GLSL";

inline constexpr const char* kColorVS = R"GLSL(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uModel;
uniform mat4 uViewProj;
void main() { gl_Position = uViewProj * uModel * vec4(aPos, 1.0); }
)GLSL";

inline constexpr const char* kColorFS = R"GLSL(#version 330 core
uniform vec4 uColor;
out vec4 oColor;
void main() { oColor = uColor; }
)GLSL";

// Screen-space quad (aPos in [0,1]^2) placed by uRect (x, y, w, h in NDC), textured.
inline constexpr const char* kTextVS = R"GLSL(#version 330 core
layout(location = 0) in vec3 aPos;
uniform vec4 uRect;
out vec2 vUV;
void main() {
  vUV = vec2(aPos.x, 1.0 - aPos.y);
  gl_Position = vec4(uRect.xy + aPos.xy * uRect.zw, 0.0, 1.0);
}
)GLSL";

inline constexpr const char* kTextFS = R"GLSL(#version 330 core
uniform sampler2D uTex;
uniform vec4 uColor;
in vec2 vUV;
out vec4 oColor;
void main() {
  float a = texture(uTex, vUV).r;
  oColor = vec4(uColor.rgb, uColor.a * a);
}
)GLSL";

// Full-screen background, coloured by the style's fragment shader from gl_FragCoord.
inline constexpr const char* kBackdropVS = R"GLSL(#version 330 core
layout(location = 0) in vec3 aPos;
void main() { gl_Position = vec4(aPos.xy * 2.0 - 1.0, 0.9999, 1.0); }
)GLSL";

}  // namespace grove::render::shaders
