// render_hash [OUT_PREFIX]: renders the test corridor (with sun and camera noise) and
// prints "<fnv1a64 of image> <of ids> <of radiance>" in hex. With OUT_PREFIX it also
// writes OUT_PREFIX.png and OUT_PREFIX_ids.png. On lineseg::Error it prints
// "render_hash: error: <message>" to stderr and exits with status 1.
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "scenegen/render/renderer.h"
#include "scenegen/testing/test_worlds.h"

namespace {

uint64_t Fnv1a64(const cv::Mat& m) {
  uint64_t h = 1469598103934665603ull;
  for (int r = 0; r < m.rows; ++r) {
    const uint8_t* p = m.ptr<uint8_t>(r);
    for (size_t k = 0; k < m.cols * m.elemSize(); ++k) h = (h ^ p[k]) * 1099511628211ull;
  }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lineseg::scenegen;
  try {
    testing::CorridorOptions options;
    options.sun = true;
    const World world = testing::MakeCorridor(options);
    CameraEffects effects;
    effects.shot_noise = 0.02f;
    effects.read_noise = 0.01f;
    effects.vignetting = 0.2f;
    effects.blur_sigma_px = 0.6f;
    effects.jpeg_quality = 90;
    effects.noise_seed = 7;
    Renderer renderer;
    const RenderedView view = renderer.Render(world, testing::CorridorCamera(), effects);
    std::printf("%016llx %016llx %016llx\n", (unsigned long long)Fnv1a64(view.image),
                (unsigned long long)Fnv1a64(view.ids), (unsigned long long)Fnv1a64(view.radiance));
    if (argc > 1) {
      lineseg::WriteImage(std::string(argv[1]) + ".png", view.image);
      lineseg::WriteImage(std::string(argv[1]) + "_ids.png", view.ids);
    }
  } catch (const lineseg::Error& e) {
    std::fprintf(stderr, "render_hash: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
