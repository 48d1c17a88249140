#pragma once
// GLSL 4.50 sources of the renderer's two programs (see shaders.cc and README.md).

namespace lineseg::scenegen::shaders {

// Main pass: linear Blinn-Phong radiance into colour attachment 0 (RGBA32F) and the
// object id into colour attachment 1 (R16UI).
// kSceneFragment has no #version line: prepend kSceneFragmentHeaderSun or ...NoSun.
extern const char* const kSceneVertex;
extern const char* const kSceneFragment;
extern const char* const kSceneFragmentHeaderSun;
extern const char* const kSceneFragmentHeaderNoSun;
// Sun shadow-map pass: depth only, orthographic from the sun.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

// Binding points and vertex attribute locations shared by the C++ side and the shaders.
constexpr int kMaterialsBinding = 0;  // SSBO of GpuMaterial
constexpr int kMaxLights = 64;        // MAX_LIGHTS of the fragment shader headers
constexpr int kShadowMapUnit = 0;     // texture unit of the sun's shadow map

}  // namespace lineseg::scenegen::shaders
