#pragma once
// The OSMesa (offscreen, llvmpipe) renderer of a World seen by a pinhole Camera: the image a
// camera would deliver, the GL instance-id mask and the linear radiance. Shading model and
// post-process: scenegen/render/README.md (section "Renderer").

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "scenegen/render/camera_effects.h"
#include "scenegen/world/world.h"

namespace lineseg::scenegen {

// Wall time of the parts of one Render call, ms (for the renderer's profile,
// bench/render_parts_bench.cc). The draw is waited for (glFinish) before the read-back so
// the two are told apart.
struct RenderTiming {
  double geometry = 0;  // clip + triangle fan on the CPU, vertex and material upload
  double shadow = 0;    // the sun's shadow-map pass (0 without sun)
  double draw = 0;      // main pass: radiance and instance ids, to completion
  double readback = 0;  // glReadPixels of both attachments, flip and BGR order
  double effects = 0;   // ApplyCameraEffects on the CPU
};

struct RenderedView {
  cv::Mat image;     // CV_8UC3 BGR, after CameraEffects (what a camera would deliver)
  cv::Mat ids;       // CV_16U instance ids rendered by GL (WorldFace::object_id), 0 = nothing
  cv::Mat radiance;  // CV_32FC3 BGR linear radiance before camera effects
  RenderTiming timing_ms;
};

// Mesa's software drivers this renderer accepts in GALLIUM_DRIVER (unset = Mesa's default,
// llvmpipe). Any other value (even a real hardware driver's name) crashes inside OSMesa
// context creation, so it is refused before OSMesa is called.
// Throws lineseg::Error naming the value when `gallium_driver` is non-null and neither
// "llvmpipe" nor "softpipe". Renderer() calls it with getenv("GALLIUM_DRIVER").
void CheckGalliumDriver(const char* gallium_driver);

// With `contexts` > 1 Renderers drawing at once (one per worker thread), and LP_NUM_THREADS
// unset, sets LP_NUM_THREADS=0: llvmpipe then rasterizes in the calling thread instead of
// handing the tiles to its own threads (by default one per core, per context), which on
// this 2-core machine took 8% more CPU with 2 workers (issue 15, render --random 200).
// Pixels do not depend on it. Takes effect only before the process's first Renderer
// (llvmpipe reads it once); call it first thing in a command. Returns whether it set it.
bool PreferOneRasterThreadPerContext(int contexts);

// Options of the renderer that are not part of the world or the camera.
struct RendererOptions {
  // Edge length of the sun's square shadow map, texels. The map is fitted to the
  // shadow casters as seen from the sun, so a 30 m corridor gets texels of about 1.5 cm
  // at 2048; shadow edges are accurate to about one texel.
  int shadow_map_size = 2048;

  bool Check(std::string* error) const;
};

// One OSMesa GL 4.5 core context, created once and reused for every Render call. Not
// thread-safe: use one Renderer per thread (Renderers may be made and destroyed in any
// threads at once: their contexts are created one at a time).
// Fails with lineseg::Error (clear message) when GALLIUM_DRIVER names a driver other than
// llvmpipe/softpipe (checked BEFORE calling OSMesa), or when no GL 4.5 core context can be
// made (the shaders are GLSL 4.50).
class Renderer {
 public:
  Renderer();
  explicit Renderer(const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `world` from `camera` and applies `effects` (ApplyCameraEffects). Throws
  // lineseg::Error on an invalid camera (size, focal lengths, near/far), a face with fewer
  // than 3 vertices, a uv count different from the vertex count, a material index out of
  // range, an object id outside [0, 65535], or invalid effects.
  RenderedView Render(const World& world, const Camera& camera, const CameraEffects& effects);

  std::string GlRenderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string GlVersion() const;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lineseg::scenegen
