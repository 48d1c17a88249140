#pragma once
// GLSL 4.50 sources of the renderer's programs (see shaders.cc and README.md).

#include <string>

namespace lineseg::scenegen::shaders {

// Main pass: linear Blinn-Phong radiance into colour attachment 0 (RGBA32F) and the
// object id into colour attachment 1 (R16UI).
// kSceneFragment has no #version line: prepend SceneFragmentHeader(variant).
extern const char* const kSceneVertex;
extern const char* const kSceneFragment;

// The scene program is compiled once per variant that a frame uses: with or without the
// sun, per texture kind (0 flat, 1 tiles, 2 wood grain: GpuMaterial's kind) and glossy or
// matte (gloss > 0 or 0). Each face is drawn with its material's variant, so a fragment
// runs only its own texture's code and a matte face skips the specular lobe; llvmpipe
// would otherwise run every side of those branches over its SIMD lanes. A variant computes
// what the general shader computes for its materials (a matte face's specular term is an
// exact 0 there), so the frame is the same.
struct SceneVariant {
  bool sun = false;
  int kind = 0;  // 0, 1 or 2
  bool glossy = false;
  // 0 .. kNumSceneVariants - 1.
  int Index() const { return (sun ? 6 : 0) + 2 * kind + (glossy ? 1 : 0); }
};
constexpr int kNumSceneVariants = 12;
// "#version 450 core" and the variant's #defines (SUN, KIND, GLOSSY, MAX_LIGHTS).
std::string SceneFragmentHeader(const SceneVariant& variant);
// Sun shadow-map pass: depth only, orthographic from the sun.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

// Binding points and vertex attribute locations shared by the C++ side and the shaders.
constexpr int kMaterialsBinding = 0;  // SSBO of GpuMaterial
constexpr int kMaxLights = 64;        // MAX_LIGHTS of the fragment shader headers
constexpr int kShadowMapUnit = 0;     // texture unit of the sun's shadow map

}  // namespace lineseg::scenegen::shaders
