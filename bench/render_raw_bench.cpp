// The raw llvmpipe limit of `unfurl render`: the same frames' draw and read-back (Renderer::Render)
// and nothing else: no overlays, no PNG, no files. Each frame's draw list is built untimed just
// before it is drawn (120 lists of the 48-rib scene's reflector held at once would only measure
// memory). Usage: render_raw_bench SCENE [--size WxH] [--msaa S] [--frames N] [--view NAME]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "animate/antenna_animation.h"
#include "core/error.h"
#include "render/renderer.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

int Run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: render_raw_bench SCENE [--size WxH] [--msaa S] [--frames N] [--view NAME]\n");
    return 2;
  }
  const SceneDesc scene = LoadScene(argv[1]);
  RenderOptions options;
  options.width = scene.render.width.value;
  options.height = scene.render.height.value;
  options.msaa = scene.render.msaa.value;
  int frames = scene.render.frames.value;
  std::string view_name;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--size") {
      if (std::sscanf(value.c_str(), "%dx%d", &options.width, &options.height) != 2) return 2;
    } else if (flag == "--msaa") {
      options.msaa = std::atoi(value.c_str());
    } else if (flag == "--frames") {
      frames = std::atoi(value.c_str());
    } else if (flag == "--view") {
      view_name = value;
    } else {
      std::fprintf(stderr, "render_raw_bench: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  const ViewDesc* view = &scene.views.front();
  for (const ViewDesc& v : scene.views) {
    if (v.name.value == view_name) view = &v;
  }
  AntennaAnimation animation(scene);
  Renderer renderer(options);
  // the camera `render` frames (no colour bar reserve: the scenes benchmarked colour no deviation)
  const Camera camera = animation.FrameView(*view, static_cast<double>(options.width) / options.height);

  using Clock = std::chrono::steady_clock;
  double draw_s = 0, read_back_s = 0, render_s = 0;
  Image image;
  for (int i = 0; i < frames; ++i) {
    const double fraction = frames == 1 ? 1.0 : static_cast<double>(i) / (frames - 1);
    DrawList list = animation.FrameAt(animation.TimeAt(fraction), camera);
    list.feature_lines = view->feature_lines.value;
    const Clock::time_point start = Clock::now();
    renderer.Render(list, &image);
    render_s += std::chrono::duration<double>(Clock::now() - start).count();
    draw_s += renderer.LastFrameTimes().draw_s;
    read_back_s += renderer.LastFrameTimes().read_back_s;
  }
  std::printf("raw: %d frames %dx%d msaa %d: Renderer::Render %.3f s (draw %.3f s, read-back %.3f s), "
              "%.1f ms/frame, %.2f frames/s\n",
              frames, options.width, options.height, options.msaa, render_s, draw_s, read_back_s,
              1000.0 * render_s / frames, frames / render_s);
  return 0;
}

}  // namespace
}  // namespace unfurl

int main(int argc, char** argv) {
  try {
    return unfurl::Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  }
}
