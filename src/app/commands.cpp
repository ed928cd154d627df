// The subcommands: each reads its arguments, runs the stages in data-flow order and writes its
// outputs through output/, so that bad input is found before any file is written.
#include "app/commands.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <iterator>
#include <chrono>
#include <map>
#include <csignal>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string_view>

#include "animate/antenna_animation.h"
#include "animate/colormap.h"
#include "plot/overlay.h"
#include "reflector/surface_accuracy.h"
#include "app/cli.h"
#include "app/blank_view.h"
#include "app/composite.h"
#include "app/contact_sheet.h"
#include "app/frame_pipeline.h"
#include "app/golden.h"
#include "app/plot_files.h"
#include "app/render_resume.h"
#include "app/scene_sampling.h"
#include "assets/mesh_io.h"
#include "assets/thesis_parts.h"
#include "core/count_text.h"
#include "core/error.h"
#include "core/suggest.h"
#include "image/diff.h"
#include "image/png.h"
#include "mechanism/rope_pulley.h"
#include "mechanism/seven_bar_ring.h"
#include "mechanism/six_bar_statics.h"
#include "output/file_writer.h"
#include "output/progress.h"
#include "output/sha256.h"
#include "output/video.h"
#include "core/warning.h"
#include "plot/diagram.h"
#include "plot/plot.h"
#include "render/renderer.h"
#include "scene/scene_limits.h"
#include "scene/scene_parser.h"

namespace unfurl {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const char kDefaultScene[] = "scenes/six_bar.toml";
// frames that may wait for the writer thread behind the one it encodes: one is enough to keep
// both cores busy, since a frame's encode is shorter than its render; each costs a frame of memory.
// llvmpipe's rasteriser threads (LP_NUM_THREADS, the core count by default) are left as they are,
// though with the writer thread that makes three busy threads on 2 cores: measured (paired runs,
// medians, 2 cores), one rasteriser thread beside the writer took 1.47x the wall time of two
// (antenna_48.toml, 1280x720, no MSAA, 31 frames: 12.76 s against 8.74 s; the default scene under
// load: 1.15x), since llvmpipe's fragment shading is over 90 % of a frame and the encoder about
// 4 %. Lowering the writer thread's priority (nice 10) changed nothing measurable (0.99x), and the
// pipeline against the serial run (--pipeline-depth 0) took 0.96x the wall time there.
constexpr int kPipelineDepth = 1;

bool WantsHelp(const ParsedArgs& parsed, const char* help) {
  if (!parsed.Has("--help")) return false;
  std::fputs(help, stdout);
  return true;
}

// The default scene is found from the working folder, or else in the source tree unfurl was built
// from, so `build/unfurl render` works wherever it is started.
std::string DefaultScenePath() {
  if (fs::exists(kDefaultScene)) return kDefaultScene;
  const fs::path built = fs::path(UNFURL_SOURCE_DIR) / kDefaultScene;
  if (fs::exists(built)) return built.string();
  return kDefaultScene;
}

std::string SceneArgument(const ParsedArgs& parsed, const std::string& command, bool optional) {
  if (parsed.positional.size() > 1) {
    throw InputError("'unfurl " + command + "' takes one scene file, got " +
                     std::to_string(parsed.positional.size()) + " (" + parsed.positional[1] + "?)");
  }
  if (parsed.positional.empty()) {
    if (optional) return DefaultScenePath();
    throw InputError("'unfurl " + command + "' needs a scene file (unfurl " + command + " --help)");
  }
  return parsed.positional[0];
}

// The views a command draws: all of the scene's, or the one --view names.
// With `composites`, --view may name a [[composite]] instead, and then no view is drawn.
std::vector<ViewDesc> SelectViews(const SceneDesc& scene, const ParsedArgs& parsed, bool composites = false) {
  if (!parsed.Has("--view")) return scene.views;
  const std::string name = parsed.Get("--view");
  std::vector<std::string> names;
  for (const ViewDesc& view : scene.views) {
    if (view.name.value == name) return {view};
    names.push_back(view.name.value);
  }
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  for (const CompositeDesc& composite : scene.composites) {
    if (!composites) break;
    if (composite.name.value == name) return {};
    known += (composite.name.value == scene.composites.front().name.value ? "; composites: " : ", ") + composite.name.value;
    names.push_back(composite.name.value);
  }
  throw InputError("--view: scene " + scene.path + " has no view '" + name + "'" +
                   DidYouMean(name, std::vector<std::string_view>(names.begin(), names.end())) +
                   " (it has: " + known + ")");
}


// picture size and samples: the scene's [render] table, overridden by --size and --msaa;
// the GL backend from --gl (OSMesa by default)
RenderOptions ReadRenderOptions(const SceneDesc& scene, const ParsedArgs& parsed) {
  RenderOptions options;
  options.width = scene.render.width.value;
  options.height = scene.render.height.value;
  options.msaa = scene.render.msaa.value;
  if (parsed.Has("--size")) ParseSize("--size", parsed.Get("--size"), &options.width, &options.height);
  if (parsed.Has("--msaa")) options.msaa = ParseMsaa("--msaa", parsed.Get("--msaa"));
  options.fxaa = parsed.Has("--fxaa");
  if (parsed.Has("--gl")) {
    const std::optional<GlBackend> backend = ParseGlBackend(parsed.Get("--gl"));
    if (!backend) throw InputError("--gl " + parsed.Get("--gl") + ": must be osmesa or egl");
    options.backend = *backend;
  }
  return options;
}

std::string FrameName(const std::string& view, int index) {
  char name[64];
  std::snprintf(name, sizeof(name), "_%05d.png", index);
  return view + name;
}

// --deviation: the reflector coloured by its axial deviation (or the scene's color_by_deviation)
void ApplyDeviationFlag(const ParsedArgs& parsed, const SceneDesc& scene, AntennaAnimation* animation) {
  if (!parsed.Has("--deviation")) return;
  if (!scene.reflector.present) {
    throw InputError(SourceLoc{scene.path, 0, 0}, "--deviation colours the reflector, and the scene has no [reflector] table");
  }
  animation->SetColorByDeviation(true);
}

// the colour bar of the reflector coloured by its deviation: viridis from 0 to the scale's top
ColorBar DeviationBar(const AntennaAnimation& animation) {
  ColorBar bar;
  bar.title = "axial deviation (mm)";
  bar.lo = 0;
  bar.hi = animation.reflector()->deviation_range_mm();
  for (const auto& c : kViridisSrgb) bar.stops.push_back(Rgb{c[0], c[1], c[2]});
  return bar;
}

// the share of the picture's width the colour bar takes, when there is one: the antenna is framed
// in the rest
double ColorBarReserve(const AntennaAnimation& animation, const RenderOptions& options) {
  if (!animation.color_by_deviation()) return 0.0;
  return std::min(0.5, ColorBarReservePx(DeviationBar(animation), options.height) / options.width);
}

// the caption of a frame at `t_s`: the scene's title, then on a line of its own (so that a long
// title, cut short, never hides it) the time and how far the ribs have opened,
// "t = 4.00 s · 50 % deployed" (AntennaAnimation::DeployedFraction)
std::string CaptionAt(const AntennaAnimation& animation, double t_s) {
  char when[64];
  std::snprintf(when, sizeof when, "t = %.2f s \u00b7 %.0f %% deployed", t_s,
                100.0 * animation.DeployedFraction(t_s));
  const std::string& title = animation.scene().title.value;
  return title.empty() ? std::string(when) : title + "\n" + when;
}

// the legend's entries: the scene's own, or the materials `view` draws
std::vector<LegendEntry> LegendEntries(const AntennaAnimation& animation, const ViewDesc& view) {
  std::vector<LegendEntry> entries;
  for (const AntennaAnimation::LegendItem& item : animation.LegendItems(&view)) {
    entries.push_back({item.text, Rgb{item.color_srgb.x(), item.color_srgb.y(), item.color_srgb.z()}});
  }
  return entries;
}

// the [[label]]s `view` shows at t_s, projected with the frame's camera and laid out clear of the
// drawing and of the other overlays (`mm_per_pixel` 0: no scale bar); a label whose anchor is
// behind the eye or off the picture is left out of this frame
void DrawViewLabels(const AntennaAnimation& animation, const DrawList& list, const ViewDesc& view, double t_s,
                    const std::string& caption, double mm_per_pixel, const std::string& legend_title,
                    const std::vector<LegendEntry>& legend, Image* image) {
  const std::vector<AntennaAnimation::LabelAnchor> anchors = animation.LabelAnchorsAt(view, t_s);
  if (anchors.empty()) return;
  std::vector<Label> labels;
  for (const AntennaAnimation::LabelAnchor& anchor : anchors) {
    const PixelPoint p = ProjectToPixel(list.camera, anchor.p_W, image->width, image->height);
    if (!p.in_front() || p.px.x() < 0 || p.px.y() < 0 || p.px.x() > image->width || p.px.y() > image->height) continue;
    labels.push_back({anchor.text, p.px.x(), p.px.y()});
  }
  LabelArea area;
  for (const RowSpan& row : ProjectedRowSpans(list, image->width, image->height)) area.rows.emplace_back(row.lo, row.hi);
  // keep clear of the legend (top-left), the caption (bottom-left), the scale bar (bottom-right)
  // and the colour bar (right)
  const double gap = 0.01 * image->height;
  if (const OverlayBox box = LegendBox(legend_title, legend, image->width, image->height); !box.empty()) {
    area.top_left = box.y + box.h + gap;
  }
  if (const OverlayBox box = CaptionBox(caption, image->width, image->height); !box.empty()) {
    area.bottom_left = image->height - box.y + gap;
  }
  if (mm_per_pixel > 0) area.bottom_right = image->height - ScaleBarBox(mm_per_pixel, image->width, image->height).y + gap;
  if (animation.color_by_deviation()) {
    area.right_limit = image->width - ColorBarReservePx(DeviationBar(animation), image->height);
  }
  DrawLabels(LayOutLabels(labels, area, image->width, image->height), image);
}

// wall time of the render loop's stages on the GL thread, summed over the frames it drew
// (figures drawn again included), seconds
struct StageTimes {
  double solve_s = 0.0;  // the mechanism's solve and the draw list
  double draw_s = 0.0;
  double read_back_s = 0.0;
  double overlay_s = 0.0;
  int drawn = 0;
  // the renderer's passes, summed by name in the order first drawn
  std::vector<PassTime> passes;
  void AddPasses(const std::vector<PassTime>& frame) {
    for (const PassTime& pass : frame) {
      auto same = std::find_if(passes.begin(), passes.end(),
                               [&](const PassTime& p) { return std::string_view(p.name) == pass.name; });
      if (same == passes.end()) {
        passes.push_back(pass);
      } else {
        same->cpu_s += pass.cpu_s;
        same->gl_s += pass.gl_s;
      }
    }
  }
};

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// one frame of `view` as the renderer draws it, with the overlays `view` asks for and the colour
// bar when the reflector is coloured, into `image` (its buffer reused); adds its stages to `times`
void RenderFrame(Renderer& renderer, const AntennaAnimation& animation, double t_s, const Camera& camera,
                 const ViewDesc& view, Image* image, StageTimes* times) {
  const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  DrawList list = animation.ViewFrameAt(view, t_s, camera);
  list.feature_lines = view.feature_lines.value;
  times->solve_s += SecondsSince(start);
  renderer.Render(list, image);
  times->draw_s += renderer.LastFrameTimes().draw_s;
  times->read_back_s += renderer.LastFrameTimes().read_back_s;
  times->AddPasses(renderer.LastFrameTimes().passes);
  if (!WarnedDrawsNothing(view) && ShowsOnlyBackground(renderer, list, *image)) WarnDrawsNothing(view, t_s);
  const std::chrono::steady_clock::time_point overlays = std::chrono::steady_clock::now();
  if (animation.color_by_deviation()) DrawColorBar(DeviationBar(animation), image);
  // perspective: the scale holds at the target's depth only, nearer parts look longer;
  // orthographic: everywhere
  const double distance_mm = (camera.p_WEye - camera.p_WTarget).norm();
  const double mm_per_pixel =
      camera.orthographic ? 2.0 * camera.ortho_half_height_mm / image->height
                          : 2.0 * distance_mm * std::tan(0.5 * camera.fov_y_deg * kDeg) / image->height;
  // a thumbnail (under kMinLabelledHeightPx tall) is the picture alone: at the overlays' smallest
  // text the caption and scale bar would cover half of it, as labels and legend would
  const bool room = image->height >= kMinLabelledHeightPx;
  const bool scale_bar = room && view.scale_bar.value;
  const std::string caption = room && view.caption.value ? CaptionAt(animation, t_s) : "";
  const std::vector<LegendEntry> legend = view.legend.value ? LegendEntries(animation, view) : std::vector<LegendEntry>{};
  const std::string legend_title = animation.scene().legend.empty() ? "Materials" : "";
  DrawViewLabels(animation, list, view, t_s, caption, scale_bar ? mm_per_pixel : 0.0, legend_title, legend, image);
  DrawCaption(caption, image);
  if (scale_bar) DrawScaleBar(mm_per_pixel, image);
  DrawLegend(legend_title, legend, image);
  times->overlay_s += SecondsSince(overlays);
  ++times->drawn;
}

// The view a [[composite]] draws: its [[view]], without the caption (the title strip says when),
// and the size of its place in the composite
ViewDesc CompositeView(const SceneDesc& scene, const CompositeDesc& composite) {
  ViewDesc view = *std::find_if(scene.views.begin(), scene.views.end(),
                                [&](const ViewDesc& v) { return v.name.value == composite.view.value; });
  view.caption.value = false;
  return view;
}
RenderOptions CompositeViewOptions(const RenderOptions& options, const CompositeFrame& frame) {
  RenderOptions view_options = options;
  view_options.width = frame.ViewWidth();
  view_options.height = frame.ViewHeight();
  return view_options;
}

// one frame of a composite at t_s: the view drawn by `renderer` (of the view's size) into
// `view_image`, then laid out with the plots and the title strip into `image`
void RenderCompositeFrame(Renderer& renderer, const AntennaAnimation& animation, const CompositeFrame& frame,
                          double t_s, const Camera& camera, const ViewDesc& view, Image* view_image, Image* image,
                          StageTimes* times) {
  RenderFrame(renderer, animation, t_s, camera, view, view_image, times);
  const std::string caption = CaptionAt(animation, t_s);  // the title, then when
  frame.Compose(*view_image, t_s, caption.substr(caption.find('\n') + 1), image);
}

// the PNG settings: level 1 and no filter (the fastest), or the scene's [render] png_level,
// overridden by --png-level
PngOptions ReadPngOptions(const SceneDesc& scene, const ParsedArgs& parsed) {
  PngOptions png;
  png.compression_level = scene.render.png_level.value;
  if (parsed.Has("--png-level")) png.compression_level = ParseInt("--png-level", parsed.Get("--png-level"), 0, 9);
  return png;
}

// --stats: each stage's wall time summed over the frames, its share of all stages, frames per
// second end to end and the peak resident memory, to stderr
void PrintStats(const StageTimes& gl, const FramePipeline::Times& writer, int frames, double total_s,
                double loop_s, bool pipelined) {
  const std::pair<const char*, double> stages[] = {{"solve + draw list", gl.solve_s}, {"GL draw", gl.draw_s},
                                                   {"read-back", gl.read_back_s},     {"overlays", gl.overlay_s},
                                                   {"PNG encode", writer.encode_s},    {"write", writer.write_s}};
  double sum = 0.0;
  for (const auto& stage : stages) sum += stage.second;
  std::fprintf(stderr, "stats: %s and %d drawn in all (figures included); %s\n", CountText(frames, "frame").c_str(), gl.drawn,
               pipelined ? "PNG encode and write on a second thread, beside the GL thread" : "one thread");
  std::fprintf(stderr, "  %-18s %9s %9s %7s\n", "stage", "total s", "ms/frame", "share");
  for (const auto& stage : stages) {
    std::fprintf(stderr, "  %-18s %9.3f %9.2f %6.1f %%\n", stage.first, stage.second,
                 gl.drawn > 0 ? 1000.0 * stage.second / gl.drawn : 0.0, sum > 0 ? 100.0 * stage.second / sum : 0.0);
  }
  // the GL draw's passes: the GL thread's time issuing each (llvmpipe's vertex shading and
  // binning run there) and the GL timeline's between its start and the next pass's
  if (!gl.passes.empty()) {
    std::fprintf(stderr, "  %-18s %9s %9s\n", "GL pass", "CPU ms", "GL ms");
    for (const PassTime& pass : gl.passes) {
      std::fprintf(stderr, "  %-18s %9.2f %9.2f\n", pass.name, gl.drawn > 0 ? 1000.0 * pass.cpu_s / gl.drawn : 0.0,
                   gl.drawn > 0 ? 1000.0 * pass.gl_s / gl.drawn : 0.0);
    }
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::fprintf(stderr, "  end to end: %.3f s, %.2f frames/s (the frame loop alone: %.3f s, %.2f frames/s)\n",
               total_s, frames / total_s, loop_s, frames / loop_s);
  std::fprintf(stderr, "  peak memory: %.1f MiB (ru_maxrss)\n", usage.ru_maxrss / 1024.0);
}

const char kRenderHelp[] =
    "usage: unfurl render [SCENE] [--out DIR] [--size WxH] [--frames N | A:B] [--fps F] [--shard K/N]\n"
    "                     [--resume] [--quiet] [--video mp4|gif|none] [--view NAME] [--msaa S]\n"
    "                     [--fxaa] [--png-level L] [--deviation] [--stats] [--gl osmesa|egl]\n"
    "\n"
    "Solves the scene's mechanism over its drive and writes, under DIR (default out/<scene name>/):\n"
    "  frames/<view>_NNNNN.png          N frames evenly spaced in time, stowed to deployed\n"
    "  frames/<composite>_NNNNN.png     each [[composite]]: a view beside plots with a moving cursor\n"
    "  figures/{stowed,half,deployed}_<view>.png, figures/<name>.png for each [[figure]]\n"
    "  plots/<name>.png|.svg, data/<name>.csv   the plots and diagrams `unfurl plot` writes\n"
    "  contact_sheet.png                a row a view or composite, up to 8 of its frames, captioned\n"
    "  video/<view>.mp4                 with ffmpeg, once every frame is there (--video gif|none)\n"
    "  manifest.json                    every file written, with its size and SHA-256\n"
    "SCENE defaults to scenes/six_bar.toml. --size, --frames, --msaa and --png-level override the\n"
    "scene's [render] table; --view renders one of its views or composites only. --deviation\n"
    "colours the reflector by its axial deviation from the design paraboloid, with a colour bar\n"
    "(viridis, 0 to the deployed peak or [reflector] deviation_range_mm). --png-level 0..9 is the\n"
    "PNGs' zlib level (default 1, the fastest; higher levels give smaller files, slower). --stats\n"
    "prints to stderr, after the run, the wall time of each stage summed over the frames, their\n"
    "shares, frames per second and the peak memory. --gl egl renders through EGL instead of OSMesa (Mesa >= 25.1 has no OSMesa; EGL\n"
    "also reaches a GPU). --fps F: as many frames as the timeline holds at F, and the video's rate.\n"
    "--fxaa smooths edges after the samples are resolved (fast approximate anti-aliasing): with\n"
    "--msaa 1, about the speed of one sample and smoother edges, if softer ones than --msaa 4.\n"
    "--quiet says nothing when the run succeeds: no progress, no summary (warnings and errors\n"
    "still go to stderr, a failing --compare figure to stdout).\n"
    "Long renders: progress on stderr; Ctrl-C stops with every written frame whole,\n"
    "and --resume keeps the frames the manifest vouches for and draws the rest. --frames A:B draws\n"
    "frames A..B-1 of N, --shard K/N every N-th from K (K from 0); `unfurl assemble` merges the\n"
    "parts. Exit 130 when stopped.\n"
    "--compare GOLDEN_DIR [tolerances] diffs every figures/*.png against GOLDEN_DIR/<name>.png (or an\n"
    "alternate <name>_1.png, <name>_2.png...) with `unfurl diff`'s tolerances, writes DIR/compare/\n"
    "index.html and exits 1 when one differs; --update-golden rewrites the failing and missing\n"
    "references (--add-alternate: as a new <name>_N.png) and GOLDEN_DIR/golden.json (docs/diff.md).\n";

// `check`'s lines on the reflector, when the scene has one: the deployed gores' axial deviation
// from the design paraboloid and about the best fit, the flat-gore closed forms, Ruze and gain
void PrintReflectorReport(const SceneDesc& scene, const AntennaAnimation& animation) {
  if (!animation.reflector()) return;
  const ReflectorBinding& reflector = *animation.reflector();
  SurfaceAccuracyReportSettings settings;
  settings.aperture_diameter_mm = 2 * scene.reflector.rim_radius_mm.value;
  settings.ribs = scene.layout.ribs.value;
  settings.frequency_GHz = scene.reflector.frequency_GHz.value;
  settings.aperture_efficiency = scene.reflector.aperture_efficiency.value;
  const SurfaceAccuracyReport report = ReportSurfaceAccuracy(reflector.deployed_drawn(), reflector.design(), settings);
  if (reflector.bound_gore()) {
    std::printf("  reflector: the gore of %s on every gore, %s, at most %s mm off the gores' surface\n",
                scene.reflector.gore_file.value.c_str(),
                CountText(reflector.bound_gore()->mesh.vertex_count(), "vertex", "vertices").c_str(),
                Fixed(reflector.bound_gore()->max_offset_mm, 3).c_str());
  }
  std::fputs(FormatSurfaceAccuracyReport(report).c_str(), stdout);
}

// `check` for a torsion-spring scene: the spring, the release's events and how it ends
void PrintReleaseReport(const SceneDesc& scene, const AntennaAnimation& animation) {
  const ReleaseResult& release = *animation.release();
  const ReleaseFixture& fixture = animation.release_fixture();
  const SpringFigures spring = TorsionSpringRate(fixture.ribs.front().spring);
  std::printf("%s: ok: %s, %s, %s\n", scene.path.c_str(), CountText(scene.layout.ribs.value, "rib").c_str(),
              CountText(scene.parts.size(), "part").c_str(), CountText(scene.views.size(), "view").c_str());
  std::printf("  spring: C = %s, %s active turns, k = %s N mm/rad (%s N mm/deg)\n",
              Fixed(spring.spring_index, 3).c_str(), Fixed(spring.active_turns, 4).c_str(),
              Fixed(spring.rate_Nmm_rad, 2).c_str(), Fixed(spring.rate_Nmm_rad * kDeg, 3).c_str());
  const RibBody& rib = fixture.ribs.front().body;
  std::string origin = "from [release]'s numbers";
  if (animation.rib_mass_origin().from_meshes) {
    origin = "from the meshes of";
    for (std::size_t i = 0; i < scene.release.rib_mass_parts.value.size(); ++i) {
      origin += std::string(i == 0 ? " " : ", ") + "'" + scene.release.rib_mass_parts.value[i] + "' at " +
                Fixed(scene.release.rib_densities_g_cm3.value[i], 2) + " g/cm^3";
    }
  } else if (!animation.rib_mass_origin().fallback_warning.empty()) {
    origin = "from [release]'s numbers: a mesh could not give them (see the warning)";
  }
  std::printf("  rib: m = %s g, centre of mass %s mm from the hinge at %s deg off the rib line, "
              "I = %s kg mm^2 about the hinge, %s\n",
              Fixed(rib.mass_kg * 1000, 1).c_str(), Fixed(rib.cg_distance_mm, 1).c_str(),
              Fixed(rib.cg_angle_deg, 2).c_str(), Fixed(rib.inertia_kgmm2, 1).c_str(), origin.c_str());
  int latched = 0;
  double last_latch = 0;
  for (const ReleaseEvent& e : release.events) {
    if (e.kind == ReleaseEventKind::kLatch) ++latched, last_latch = std::max(last_latch, e.t_s);
  }
  double peak = 0;
  for (double p : release.peak_rope_N) peak = std::max(peak, p);
  std::printf("  release at t = %s s; %d of %s latched, the last at t = %s s; peak rope tension %s N\n",
              Fixed(fixture.settings.t_release_s, 3).c_str(), latched, CountText(fixture.ribs.size(), "rib").c_str(),
              Fixed(last_latch, 3).c_str(), Fixed(peak, 3).c_str());
  std::printf("  %s, %s (%d rejected)\n", CountText(release.events.size(), "event").c_str(),
              CountText(release.steps_accepted, "step").c_str(), release.steps_rejected);
  PrintReflectorReport(scene, animation);
}

// the CSV to --csv FILE (atomically, or through a device or FIFO) or to standard output (none, -)
int WriteCsv(const ParsedArgs& parsed, const std::string& csv) {
  if (!parsed.Has("--csv")) {
    std::fputs(csv.c_str(), stdout);
    return 0;
  }
  const std::string path = parsed.Get("--csv");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) CreateDirectories(parent.string());
  if (WriteOutputFile(path, std::vector<std::uint8_t>(csv.begin(), csv.end())) == WrittenTo::kStdout) return 0;
  std::printf("%s: %s\n", path.c_str(), CountText(std::count(csv.begin(), csv.end(), '\n') - 1, "sample").c_str());
  return 0;
}


}  // namespace

namespace {

std::string JsonNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", std::abs(value) < 5e-13 ? 0.0 : value);
  return text;
}

}  // namespace

namespace {

// The contact sheet, contact_sheet.png: a row per view or composite (in name order, so that render
// and assemble agree), up to kContactColumns of its frames read back from disk (kept as their
// thumbnails), each captioned from its manifest entry, split into contact_sheet_2.png ... past
// kContactSheetMaxHeightPx (ContactPages); the caller writes the manifest after it.
void WriteContactSheet(OutputFolder* out, std::vector<std::string> names, int frames) {
  std::sort(names.begin(), names.end());
  auto number = [](const std::string& meta, const std::string& key) {
    const std::size_t at = meta.find("\"" + key + "\": ");
    return at == std::string::npos ? std::nan("") : std::strtod(meta.c_str() + at + key.size() + 4, nullptr);
  };
  const std::vector<OutputFolder::Entry> entries = out->entries();
  std::vector<ContactRow> rows;
  for (const std::string& name : names) {
    ContactRow row;
    row.title = name;
    for (int i : ContactFrames(frames)) {
      const std::string path = "frames/" + FrameName(name, i);
      ContactCell cell;
      cell.frame = ContactThumbnail(ReadPng((fs::path(out->root()) / path).string()));
      cell.caption = "frame " + std::to_string(i);
      for (const OutputFolder::Entry& e : entries) {
        if (e.path != path) continue;
        const double t = number(e.meta, "t_s"), deployed = number(e.meta, "deployed");
        char text[64];
        std::snprintf(text, sizeof text, " \u00b7 %.2f s \u00b7 %.0f %%", t, 100 * deployed);
        if (std::isfinite(t) && std::isfinite(deployed)) cell.caption += text;
      }
      row.cells.push_back(std::move(cell));
    }
    rows.push_back(std::move(row));
  }
  const std::vector<std::vector<ContactRow>> pages = ContactPages(std::move(rows));
  for (std::size_t k = 0; k < pages.size(); ++k) {
    std::vector<std::pair<std::string, std::string>> meta = {{"kind", JsonString("contact_sheet")},
                                                             {"rows", std::to_string(pages[k].size())},
                                                             {"frames", std::to_string(ContactFrames(frames).size())}};
    if (pages.size() > 1) {
      meta.insert(meta.end(), {{"page", std::to_string(k + 1)}, {"pages", std::to_string(pages.size())}});
    }
    out->Write(ContactSheetName(static_cast<int>(k)), EncodePng(MakeContactSheet(pages[k]), PngOptions{}),
               JsonFields(meta));
  }
}

// One video a view from its frames on disk, frames/<view>_NNNNN.png, through ffmpeg; returns the
// lines that announce them, for the caller to print once the manifest is written. No ffmpeg: a
// warning, and the frames stand. ffmpeg failing: its message, exit 3, the frames kept (and listed
// by ManifestOnFailure's manifest).
std::string MakeVideos(OutputFolder* out, const std::vector<std::string>& view_names, int frames, double fps,
                       VideoFormat format) {
  const std::string ffmpeg = FindFfmpeg();
  if (ffmpeg.empty()) {
    Warn(SourceLoc{}, "ffmpeg is not installed (Debian: ffmpeg): no video made; the frames are in " + out->root() +
                          "/frames");
    return "";
  }
  std::string announced;
  const std::string dir = (fs::path(out->root()) / "video").string();
  CreateDirectories(dir);
  for (const std::string& name : view_names) {
    VideoJob job;
    job.frame_pattern = (fs::path(out->root()) / "frames" / (name + "_%05d.png")).string();
    job.frame_count = frames;
    job.fps = fps;
    job.format = format;
    const std::vector<std::uint8_t> bytes = EncodeVideo(ffmpeg, job, dir);
    const std::string path = "video/" + name + "." + Extension(format);
    out->Write(path, bytes,
               JsonFields({{"kind", JsonString("video")}, {"view", JsonString(name)},
                           {"frames", std::to_string(frames)}, {"fps", JsonNumber(fps)}}));
    announced += out->root() + "/" + path + ": " + CountText(frames, "frame") + " at " + JsonNumber(fps) + " frames/s\n";
  }
  return announced;
}

}  // namespace

namespace {

// Which of a view's N frames this run renders: a range [first, end) (--frames A:B) and every
// shards-th frame from shard (--shard K/N, 0-based). The whole animation by default.
struct FrameSelection {
  int count = 1;
  int first = 0, end = 1;
  int shard = 0, shards = 1;
  std::string spec;  // as given, for the manifest and messages; empty for the whole animation

  bool Has(int i) const { return i >= first && i < end && i % shards == shard; }
  bool whole() const { return first == 0 && end == count && shards == 1; }
  // the figures, the video and the removal of stale frames belong to the run that has frame 0
  bool owns_figures() const { return Has(0) || (first == 0 && shard == 0); }
  int selected() const {
    int n = 0;
    for (int i = first; i < end; ++i) n += Has(i) ? 1 : 0;
    return n;
  }
};

// "--frames A:B" (half-open, either end may be left out: "A:" to the end, ":B" from the start)
void ParseFrameRange(const std::string& text, FrameSelection* sel) {
  const std::size_t colon = text.find(':');
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  const int n = sel->count;
  sel->first = a.empty() ? 0 : ParseInt("--frames " + text + ": A", a, 0, std::max(n - 1, 0));
  sel->end = b.empty() ? n : ParseInt("--frames " + text + ": B", b, 0, n);
  if (sel->end <= sel->first) {
    throw InputError("--frames " + text + ": the range A:B holds frames A to B - 1, so B must be greater than A");
  }
}

// "--shard K/N": every N-th frame from frame K, K in 0..N-1
void ParseShard(const std::string& text, FrameSelection* sel) {
  const std::size_t slash = text.find('/');
  auto whole_number = [](const std::string& t) {
    return !t.empty() && t.size() < 9 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::string k = slash == std::string::npos ? "" : text.substr(0, slash);
  const std::string n = slash == std::string::npos ? "" : text.substr(slash + 1);
  if (!whole_number(k) || !whole_number(n)) {
    throw InputError("--shard " + text + ": must be K/N, two whole numbers (shard K of N, K from 0)");
  }
  sel->shard = std::stoi(k);
  sel->shards = std::stoi(n);
  if (sel->shards < 1) throw InputError("--shard " + text + ": N must be at least 1");
  if (sel->shard >= sel->shards) {
    throw InputError("--shard " + text + ": K must be within 0.." + std::to_string(sel->shards - 1) +
                     " (shards count from 0, as Kubernetes' JOB_COMPLETION_INDEX and `seq 0 $((N - 1))`)");
  }
}

// Ctrl-C (SIGINT) and SIGTERM during a render: the frame being drawn is finished and written,
// then the run stops with every written frame complete and listed in the manifest.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void RequestStop(int) { g_stop_requested = 1; }

class StopOnSignal {
 public:
  StopOnSignal() {
    g_stop_requested = 0;
    struct sigaction action {};
    action.sa_handler = RequestStop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  bool requested() const { return g_stop_requested != 0; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace

int RunRender(const std::vector<std::string>& args) {
  const std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  // --pipeline-depth is for tests and measurements, not in --help: 0 encodes and writes on the GL
  // thread (the serial reference), 1 or more lets that many frames wait for the writer thread
  // --compare GOLDEN_DIR and its tolerances are taken out first (golden.h); the rest as before
  std::vector<std::string> render_args = args;
  GoldenRequest golden = TakeGoldenOptions(&render_args);
  const ParsedArgs parsed = ParseArgs(render_args,
                                      {{"--out", true, ""},
                                       {"--size", true, ""},
                                       {"--frames", true, ""},
                                       {"--fps", true, ""},
                                       {"--shard", true, ""},
                                       {"--resume", false, ""},
                                       {"--quiet", false, ""},
                                       {"--video", true, ""},
                                       {"--view", true, ""},
                                       {"--msaa", true, ""},
                                       {"--fxaa", false, ""},
                                       {"--png-level", true, ""},
                                       {"--deviation", false, ""},
                                       {"--stats", false, ""},
                                       {"--gl", true, ""},
                                       {"--pipeline-depth", true, ""}},
                                      "render");
  if (WantsHelp(parsed, kRenderHelp)) return 0;
  // --quiet: nothing on stdout or stderr for a run that succeeds; warnings and errors still on stderr
  const bool quiet = parsed.Has("--quiet");
  golden.quiet = quiet;

  // every input is read and checked before the first file is written
  const SceneDesc scene = LoadScene(SceneArgument(parsed, "render", true));
  const RenderOptions options = ReadRenderOptions(scene, parsed);
  const PngOptions png = ReadPngOptions(scene, parsed);
  const int depth = parsed.Has("--pipeline-depth") ? ParseInt("--pipeline-depth", parsed.Get("--pipeline-depth"), 0, 8)
                                                   : kPipelineDepth;
  const std::vector<ViewDesc> views = SelectViews(scene, parsed, true);
  AntennaAnimation animation(scene);
  ApplyDeviationFlag(parsed, scene, &animation);
  const std::string out_dir =
      parsed.Has("--out") ? parsed.Get("--out") : (fs::path("out") / scene.name.value).string();
  // the composites (all, or the one --view names) and the data they plot, checked before any
  // file is written; a picture too small for plots beside a view draws none, with a warning
  const DataTable data =
      scene.composites.empty() ? DataTable{} : SceneData(scene, animation, SceneSampleTimes(scene, animation), true);
  std::vector<std::pair<const CompositeDesc*, CompositeFrame>> composites;
  for (const CompositeDesc& c : scene.composites) {
    if (parsed.Has("--view") && parsed.Get("--view") != c.name.value) continue;
    try {
      composites.emplace_back(&c, CompositeFrame(c, data, scene.title.value, options.width, options.height));
    } catch (const CompositeTooSmall& e) {
      // a thumbnail is the picture alone, as it has no labels: a warning only when asked for by name
      if (options.height >= kMinLabelledHeightPx || parsed.Has("--view")) Warn(e.loc(), e.message());
    }
  }

  // the timeline: N frames evenly spaced from stowed to deployed; with an fps, as many as the
  // duration holds at that rate (and the video plays at it), else [render] frames
  const double duration_s = animation.TimeAt(1.0) - animation.TimeAt(0.0);
  const double fps = parsed.Has("--fps") ? ParseDouble("--fps", parsed.Get("--fps"), kMinFps, kMaxFps) : scene.render.fps.value;
  const std::string frames_arg = parsed.Get("--frames", "");
  const bool frames_is_range = frames_arg.find(':') != std::string::npos;
  FrameSelection sel;
  if (parsed.Has("--frames") && !frames_is_range) {
    sel.count = ParseInt("--frames", frames_arg, 1, kMaxFrames);
  } else if (fps > 0) {
    sel.count = static_cast<int>(std::min(static_cast<double>(kMaxFrames), std::round(duration_s * fps) + 1));
  } else {
    sel.count = scene.render.frames.value;
  }
  sel.end = sel.count;
  if (frames_is_range) {
    ParseFrameRange(frames_arg, &sel);
    sel.spec = "--frames " + frames_arg;
  }
  if (parsed.Has("--shard")) {
    ParseShard(parsed.Get("--shard"), &sel);
    sel.spec += (sel.spec.empty() ? "" : " ") + std::string("--shard ") + parsed.Get("--shard");
  }
  const int frames = sel.count;
  const double video_fps = fps > 0 ? fps : (duration_s > 0 && frames > 1 ? (frames - 1) / duration_s : 24.0);
  const std::string video_name = parsed.Has("--video") ? parsed.Get("--video") : scene.render.video.value;
  const std::optional<VideoFormat> video_format = ParseVideoFormat("--video", video_name);  // none: no video
  const std::string scene_sha256 = Sha256Hex(ReadFileBytes(scene.path));
  const std::string size_text = std::to_string(options.width) + "x" + std::to_string(options.height);

  // the folder, locked for this run: a second unfurl writing it is refused here (exit 2)
  OutputFolder out(out_dir);
  Renderer renderer(options);
  // the views that animate: a figures_only view (a close-up) gives its [[figure]]s alone
  std::vector<ViewDesc> animated;
  std::copy_if(views.begin(), views.end(), std::back_inserter(animated),
               [](const ViewDesc& v) { return !v.figures_only.value; });
  // the manifest's fields: every input that changes a file's bytes, for --resume to check
  std::string selected_names;
  for (const ViewDesc& view : views) selected_names += (selected_names.empty() ? "" : ", ") + JsonString(view.name.value);
  for (const auto& c : composites) selected_names += (selected_names.empty() ? "" : ", ") + JsonString(c.first->name.value);
  std::vector<std::pair<std::string, std::string>> fields = {{"unfurl", JsonString(UNFURL_VERSION)},
                                                             {"scene", JsonString(scene.path)},
                                                             {"scene_sha256", JsonString(scene_sha256)},
                                                             {"mesh_sha256", MeshFilesField(scene)},
                                                             {"renderer", JsonString(renderer.Description())},
                                                             {"size", JsonString(size_text)},
                                                             {"msaa", std::to_string(renderer.Samples())},
                                                             {"fxaa", options.fxaa ? "true" : "false"},
                                                             {"png_level", std::to_string(png.compression_level)},
                                                             {"deviation", animation.color_by_deviation() ? "true" : "false"},
                                                             {"frames", std::to_string(frames)},
                                                             {"fps", JsonNumber(video_fps)},
                                                             {"video", JsonString(video_name)},
                                                             {"views", "[" + selected_names + "]"}};
  if (!sel.whole()) fields.emplace_back("selection", JsonString(sel.spec));

  // --resume: what an earlier run of the same render left, checked file by file
  std::vector<OutputFolder::Entry> done_files;
  const std::string earlier_manifest = (fs::path(out_dir) / "manifest.json").string();
  std::error_code status_ec;
  const fs::file_status there = fs::symlink_status(earlier_manifest, status_ec);  // a link is not followed
  if (parsed.Has("--resume") && fs::exists(there)) {
    if (out.earlier() == nullptr) {
      // the folder read none: say why, never open what is not a regular file (a FIFO would hang)
      if (!fs::is_regular_file(there)) {
        throw InputError(SourceLoc{earlier_manifest, 0, 0},
                         "--resume: not a regular file, so not a manifest unfurl wrote; start without --resume");
      }
      ReadManifest(earlier_manifest);  // throws what is wrong with it
    }
    UNFURL_CHECK(out.earlier() != nullptr);
    CheckResumeMatches(*out.earlier(), fields, out_dir);
    done_files = VerifiedEarlierFiles(*out.earlier(), out_dir);
  }
  std::map<std::string, OutputFolder::Entry> done;  // by path
  for (const OutputFolder::Entry& e : done_files) done.emplace(e.path, e);
  auto is_done = [&](const std::string& path) { return done.count(path) > 0; };
  // the files this run may write over leave the manifest before the first is touched
  std::vector<std::string> names;
  for (const ViewDesc& view : animated) names.push_back(view.name.value);
  for (const auto& c : composites) names.push_back(c.first->name.value);
  out.Begin(fields, [&](const std::string& path) {
    if (is_done(path)) return false;
    const std::size_t slash = path.find('/');
    const std::string folder = path.substr(0, slash == std::string::npos ? 0 : slash);
    const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
    for (const std::string& name : names) {
      // a whole render's frames of a view, stale ones included; a part's, its own
      if (folder == "frames" && IsFrameOf(file, name)) return sel.whole() || sel.Has(std::atoi(file.c_str() + name.size() + 1));
      if (folder == "video" && sel.whole() && (file == name + ".mp4" || file == name + ".gif")) return true;
    }
    if (path == "contact_sheet.png") return sel.whole() && !names.empty();
    if (!sel.owns_figures()) return false;
    if (folder == "plots" || folder == "data") return true;
    for (const ViewDesc& view : animated) {
      for (const char* state : {"stowed", "half", "deployed"}) {
        if (path == std::string("figures/") + state + "_" + view.name.value + ".png") return true;
      }
    }
    for (const FigureDesc& figure : scene.figures) {
      const bool drawn = std::any_of(views.begin(), views.end(), [&](const ViewDesc& v) { return v.name.value == figure.view.value; });
      if (drawn && path == "figures/" + figure.name.value + ".png") return true;
    }
    return false;
  });
  // from here on a run that fails leaves the manifest of what it completed
  ManifestOnFailure on_failure(&out, &fields);
  // a file --resume found whole is kept as it is, and listed again
  auto already_done = [&](const std::string& path) {
    const auto found = done.find(path);
    if (found == done.end()) return false;
    out.Record(found->second);
    return true;
  };
  const double aspect = static_cast<double>(options.width) / options.height;
  StageTimes times;
  StopOnSignal stop;
  // a test's stand-in for Ctrl-C: the run stops itself after this many frames
  const char* stop_after_env = std::getenv("UNFURL_TEST_STOP_AFTER_FRAMES");
  const int stop_after = stop_after_env != nullptr ? std::atoi(stop_after_env) : -1;
  const int selected = sel.selected() * static_cast<int>(animated.size() + composites.size());
  Progress progress(out.root(), selected, quiet ? ProgressMode::kQuiet : ProgressMode::kAuto);
  int submitted = 0, written_new = 0;
  const std::chrono::steady_clock::time_point loop_start = std::chrono::steady_clock::now();
  // the GL thread renders frame i + 1 while the writer thread encodes and writes frame i
  FramePipeline pipeline(&out, png, depth);
  for (const ViewDesc& view : animated) {
    if (stop.requested()) break;
    const ViewCamera cameras = animation.CameraFor(view, aspect, ColorBarReserve(animation, options));
    const std::string& name = view.name.value;
    auto meta = [&](const char* kind, double t, int frame, const char* state) {
      std::vector<std::pair<std::string, std::string>> entry = {{"kind", JsonString(kind)}, {"view", JsonString(name)}};
      if (frame >= 0) entry.emplace_back("frame", std::to_string(frame));
      if (state != nullptr) entry.emplace_back("state", JsonString(state));
      entry.emplace_back("t_s", JsonNumber(t));
      entry.emplace_back("deployed", JsonNumber(animation.DeployedFraction(t)));
      return JsonFields(entry);
    };
    // a figure whose instant is also a frame's (stowed is frame 0, deployed the last, half the
    // middle one of an odd count) reuses that frame's bytes instead of drawing it again
    const std::pair<const char*, double> figures[] = {{"stowed", 0.0}, {"half", 0.5}, {"deployed", 1.0}};
    const bool figures_here = sel.owns_figures();
    std::vector<std::vector<std::uint8_t>> figure_png(std::size(figures));
    for (int i = 0; i < frames && !stop.requested(); ++i) {
      if (!sel.Has(i)) continue;
      const double fraction = frames == 1 ? 1.0 : static_cast<double>(i) / (frames - 1);
      const double t = animation.TimeAt(fraction);
      const std::string path = "frames/" + FrameName(name, i);
      if (already_done(path)) {
        progress.FrameDone(true);
        continue;
      }
      Image image = pipeline.TakeImage();
      RenderFrame(renderer, animation, t, cameras.At(t), view, &image, &times);
      std::vector<std::vector<std::uint8_t>*> keep;
      for (std::size_t f = 0; f < std::size(figures) && figures_here; ++f) {
        if (figures[f].second == fraction) keep.push_back(&figure_png[f]);
      }
      pipeline.Submit(std::move(image), path, std::move(keep), meta("frame", t, i, nullptr));
      progress.FrameDone();
      ++written_new;
      if (++submitted == stop_after) std::raise(SIGINT);
    }
    pipeline.Finish();
    if (stop.requested()) break;
    if (!figures_here) continue;
    // the figures no frame gave are drawn and encoded; then all three are written, in order
    for (std::size_t f = 0; f < std::size(figures); ++f) {
      const std::string path = std::string("figures/") + figures[f].first + "_" + name + ".png";
      if (!figure_png[f].empty() || already_done(path)) continue;
      Image image = pipeline.TakeImage();
      const double t = animation.TimeAt(figures[f].second);
      RenderFrame(renderer, animation, t, cameras.At(t), view, &image, &times);
      pipeline.Submit(std::move(image), "", {&figure_png[f]});
    }
    pipeline.Finish();
    if (sel.whole()) out.RemoveStale("frames", name);
    for (std::size_t f = 0; f < std::size(figures); ++f) {
      const std::string path = std::string("figures/") + figures[f].first + "_" + name + ".png";
      if (figure_png[f].empty()) continue;  // already done, as --resume found it
      const double t = animation.TimeAt(figures[f].second);
      out.Write(path, figure_png[f], meta("figure", t, -1, figures[f].first));
    }
  }
  // the scene's named figures ([[figure]]), by the run that draws the figures
  int named_figures = 0;
  if (sel.owns_figures() && !stop.requested()) {
    for (const FigureDesc& figure : scene.figures) {
      const auto view = std::find_if(views.begin(), views.end(),
                                     [&](const ViewDesc& v) { return v.name.value == figure.view.value; });
      const std::string path = "figures/" + figure.name.value + ".png";
      if (view == views.end() || already_done(path)) continue;  // --view chose another view
      const ViewCamera cameras = animation.CameraFor(*view, aspect, ColorBarReserve(animation, options));
      const double t = animation.TimeAt(figure.at.value);
      Image image = pipeline.TakeImage();
      RenderFrame(renderer, animation, t, cameras.At(t), *view, &image, &times);
      std::vector<std::pair<std::string, std::string>> meta = {{"kind", JsonString("figure")},
                                                               {"name", JsonString(figure.name.value)},
                                                               {"view", JsonString(figure.view.value)}};
      if (!figure.title.value.empty()) meta.emplace_back("title", JsonString(figure.title.value));
      meta.emplace_back("t_s", JsonNumber(t));
      meta.emplace_back("deployed", JsonNumber(animation.DeployedFraction(t)));
      pipeline.Submit(std::move(image), path, {}, JsonFields(meta));
      ++named_figures;
    }
    pipeline.Finish();
  }
  // the composites' frames: the view drawn at its place's size by a renderer of that size, then
  // the plots with their cursor at the frame's time and the title strip around it
  for (auto& [desc, composite] : composites) {
    if (stop.requested()) break;
    const std::string& name = desc->name.value;
    const ViewDesc view = CompositeView(scene, *desc);
    const RenderOptions view_options = CompositeViewOptions(options, composite);
    std::unique_ptr<Renderer> view_renderer;
    const double view_aspect = static_cast<double>(view_options.width) / view_options.height;
    const ViewCamera cameras = animation.CameraFor(view, view_aspect, ColorBarReserve(animation, view_options));
    Image view_image;
    for (int i = 0; i < frames && !stop.requested(); ++i) {
      if (!sel.Has(i)) continue;
      const double fraction = frames == 1 ? 1.0 : static_cast<double>(i) / (frames - 1);
      const double t = animation.TimeAt(fraction);
      const std::string path = "frames/" + FrameName(name, i);
      if (already_done(path)) {
        progress.FrameDone(true);
        continue;
      }
      if (!view_renderer) view_renderer = std::make_unique<Renderer>(view_options);
      Image image = pipeline.TakeImage();
      RenderCompositeFrame(*view_renderer, animation, composite, t, cameras.At(t), view, &view_image, &image, &times);
      std::vector<std::pair<std::string, std::string>> meta = {
          {"kind", JsonString("frame")}, {"view", JsonString(name)}, {"composite", "true"},
          {"frame", std::to_string(i)},  {"t_s", JsonNumber(t)},     {"deployed", JsonNumber(animation.DeployedFraction(t))}};
      pipeline.Submit(std::move(image), path, {}, JsonFields(meta));
      progress.FrameDone();
      ++written_new;
      if (++submitted == stop_after) std::raise(SIGINT);
    }
    pipeline.Finish();
    if (sel.whole() && !stop.requested()) out.RemoveStale("frames", name);
  }
  const double loop_s = SecondsSince(loop_start);
  progress.Finish();
  // the plots and their data beside the pictures, by the run that draws the figures
  if (sel.owns_figures() && !stop.requested()) {
    std::size_t count = 0;
    for (const PlotFile& f : PlotFiles(scene, animation, &count)) out.Write(f.path, f.bytes, f.meta);
  }
  if (stop.requested()) {
    out.WriteManifest(fields, "stopped");
    std::fprintf(stderr,
                 "%s: stopped: %s written this run, each complete and in manifest.json; add --resume to the "
                 "same command to finish\n",
                 out.root().c_str(), CountText(written_new, "frame").c_str());
    return 130;  // 128 + SIGINT, as shells report an interrupted command
  }
  // the contact sheet and the videos, from the frames on disk, once the whole animation is there;
  // then the manifest, and only once it is written the summary
  if (sel.whole() && !names.empty()) WriteContactSheet(&out, names, frames);
  const std::string videos = sel.whole() && video_format && frames > 1 && !names.empty()
                                 ? MakeVideos(&out, names, frames, video_fps, *video_format)
                                 : "";
  out.WriteManifest(fields);
  on_failure.Disarm();
  const std::string named = named_figures == 0 ? "" : ", " + CountText(named_figures, "named figure");
  const std::string composites_text = composites.empty() ? "" : ", " + CountText(composites.size(), "composite");
  const std::string views_text = CountText(animated.size(), "view");
  if (quiet) {
    // the summary is success's news: --quiet says nothing
  } else if (animated.empty() && !composites.empty()) {
    // a composite alone (--view chose one)
    std::printf("%s: %d%s %s (%s, %s) and manifest.json\n", out.root().c_str(), sel.whole() ? frames : sel.selected(),
                sel.whole() ? "" : (" of " + std::to_string(frames)).c_str(),
                Noun(sel.whole() ? frames : sel.selected(), "frame").c_str(), composites_text.c_str() + 2,
                size_text.c_str());
  } else if (animated.empty()) {
    // figures_only views alone (--view chose one): their figures, no frames
    std::printf("%s: %s (%s, %s) and manifest.json\n", out.root().c_str(),
                CountText(named_figures, "named figure").c_str(), CountText(views.size(), "figures_only view").c_str(),
                size_text.c_str());
  } else if (sel.whole()) {
    std::printf("%s: %s and 3 figures per view (%s%s, %s)%s and manifest.json\n", out.root().c_str(),
                CountText(frames, "frame").c_str(), views_text.c_str(), composites_text.c_str(), size_text.c_str(),
                named.c_str());
  } else {
    std::printf("%s: %d of %s per view (%s; %s%s, %s)%s%s and manifest.json\n", out.root().c_str(), sel.selected(),
                CountText(frames, "frame").c_str(), sel.spec.c_str(), views_text.c_str(), composites_text.c_str(),
                size_text.c_str(), sel.owns_figures() ? ", 3 figures per view" : "", named.c_str());
  }
  if (!quiet) std::fputs(videos.c_str(), stdout);
  if (parsed.Has("--stats")) {
    PrintStats(times, pipeline.times(), sel.selected() * static_cast<int>(animated.size() + composites.size()),
               SecondsSince(started), loop_s, depth > 0);
  }
  if (golden.requested()) {
    std::vector<std::string> figure_paths;
    for (const OutputFolder::Entry& e : out.entries()) {
      if (e.path.rfind("figures/", 0) == 0 && fs::path(e.path).extension() == ".png") figure_paths.push_back(e.path);
    }
    return CompareWithGolden(golden, out.root(), figure_paths, !parsed.Has("--view"), renderer.Description(), size_text);
  }
  return 0;
}

int RunStill(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl still SCENE (--at FRACTION [--view NAME] | --figure NAME) [--size WxH] [--msaa S]\n"
      "                    [--fxaa] [--png-level L] [--deviation] [--gl osmesa|egl] -o FILE.png\n"
      "\n"
      "Renders one picture at deployment FRACTION in [0, 1] (0 stowed, 0.5 halfway in time,\n"
      "1 deployed) from the scene's first view, or the one --view names; a [[composite]]'s name\n"
      "draws one of its frames, the view beside its plots. --deviation colours the reflector by its\n"
      "axial deviation, with a colour bar. --png-level 0..9 is the PNG's zlib level\n"
      "(default 1, the fastest; higher levels give smaller files, slower). --gl egl renders through\n"
      "EGL instead of OSMesa (Mesa >= 25.1 has no OSMesa; EGL also reaches a GPU). --figure NAME\n"
      "draws one of the scene's [[figure]]s, its view at its instant. -o - writes the PNG to\n"
      "standard output; a device or FIFO is written through, a link to a file replaces its target.\n";
  const ParsedArgs parsed = ParseArgs(args,
                                      {{"--at", true, ""},
                                       {"--view", true, ""},
                                       {"--size", true, ""},
                                       {"--msaa", true, ""},
                                       {"--fxaa", false, ""},
                                       {"--png-level", true, ""},
                                       {"--deviation", false, ""},
                                       {"--gl", true, ""},
                                       {"--figure", true, ""},
                                       {"--output", true, "-o"}},
                                      "still");
  if (WantsHelp(parsed, kHelp)) return 0;
  if (!parsed.Has("--at") && !parsed.Has("--figure")) {
    throw InputError("'unfurl still' needs --at FRACTION (0 stowed .. 1 deployed) or --figure NAME");
  }
  if (parsed.Has("--at") && parsed.Has("--figure")) {
    throw InputError("'unfurl still': give --at or --figure, not both (a figure has its own instant)");
  }
  if (!parsed.Has("--output")) throw InputError("'unfurl still' needs -o FILE.png");
  const std::string path = parsed.Get("--output");

  const SceneDesc scene = LoadScene(SceneArgument(parsed, "still", false));
  const RenderOptions options = ReadRenderOptions(scene, parsed);
  const PngOptions png = ReadPngOptions(scene, parsed);
  double fraction = parsed.Has("--at") ? ParseDouble("--at", parsed.Get("--at"), 0.0, 1.0) : 1.0;
  // --view may name a [[composite]]: one of its frames, the view beside its plots
  const std::vector<ViewDesc> selected = SelectViews(scene, parsed, !parsed.Has("--figure"));
  const CompositeDesc* composite = nullptr;
  for (const CompositeDesc& c : scene.composites) {
    if (selected.empty() && c.name.value == parsed.Get("--view")) composite = &c;
  }
  ViewDesc view = composite != nullptr ? CompositeView(scene, *composite) : selected.front();
  if (parsed.Has("--figure")) {
    // a [[figure]] of the scene: its view and its instant
    const std::string name = parsed.Get("--figure");
    const auto figure = std::find_if(scene.figures.begin(), scene.figures.end(),
                                     [&](const FigureDesc& f) { return f.name.value == name; });
    if (figure == scene.figures.end()) {
      std::vector<std::string_view> names;
      std::string known;
      for (const FigureDesc& f : scene.figures) {
        names.push_back(f.name.value);
        known += (known.empty() ? "" : ", ") + f.name.value;
      }
      throw InputError("--figure: scene " + scene.path + " defines no figure '" + name + "'" + DidYouMean(name, names) +
                       (known.empty() ? std::string(" (it has no [[figure]] tables)") : " (it has: " + known + ")"));
    }
    fraction = figure->at.value;
    for (const ViewDesc& v : scene.views) {
      if (v.name.value == figure->view.value) view = v;
    }
  }
  AntennaAnimation animation(scene);
  ApplyDeviationFlag(parsed, scene, &animation);
  std::optional<DataTable> data;
  std::optional<CompositeFrame> frame;
  if (composite != nullptr) {
    data = SceneData(scene, animation, SceneSampleTimes(scene, animation), true);
    frame.emplace(*composite, *data, scene.title.value, options.width, options.height);  // too small: exit 2
  }
  const RenderOptions view_options = frame ? CompositeViewOptions(options, *frame) : options;
  Renderer renderer(view_options);
  const ViewCamera cameras = animation.CameraFor(view, static_cast<double>(view_options.width) / view_options.height,
                                                 ColorBarReserve(animation, view_options));
  const double t = animation.TimeAt(fraction);
  Image image, view_image;
  StageTimes times;
  if (frame) {
    RenderCompositeFrame(renderer, animation, *frame, t, cameras.At(t), view, &view_image, &image, &times);
  } else {
    RenderFrame(renderer, animation, t, cameras.At(t), view, &image, &times);
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) CreateDirectories(parent.string());
  // -o - (or /dev/stdout): the PNG alone on standard output
  if (WriteOutputFile(path, EncodePng(image, png)) == WrittenTo::kStdout) return 0;
  std::printf("%s: %s at %.3f (t = %.3f s)\n", path.c_str(),
              composite != nullptr ? composite->name.value.c_str() : view.name.value.c_str(), fraction,
              animation.TimeAt(fraction));
  return 0;
}

int RunCheck(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl check SCENE\n"
      "\n"
      "Reads and validates a scene: every key and value, every mesh file, and that the linkage\n"
      "closes over the whole drive. Writes nothing; exit 0 when the scene is good, 2 when not.\n";
  const ParsedArgs parsed = ParseArgs(args, {}, "check");
  if (WantsHelp(parsed, kHelp)) return 0;
  const SceneDesc scene = LoadScene(SceneArgument(parsed, "check", false));
  const AntennaAnimation animation(scene);
  // the composites' columns, against the data they plot (at the scene's size, or the smallest)
  if (!scene.composites.empty()) {
    const DataTable data = SceneData(scene, animation, SceneSampleTimes(scene, animation), true);
    for (const CompositeDesc& c : scene.composites) {
      try {
        CompositeFrame(c, data, scene.title.value, scene.render.width.value, scene.render.height.value);
      } catch (const CompositeTooSmall& e) {
        Warn(e.loc(), e.message());
      }
    }
  }
  if (animation.release()) {
    PrintReleaseReport(scene, animation);
    return 0;
  }
  std::size_t triangles = 0;
  for (const DrawItem& item : animation.FrameAt(animation.TimeAt(1.0), Camera{}).items) {
    triangles += item.mesh->triangle_count();
  }
  const SixBarPose stowed = animation.PoseAt(animation.TimeAt(0.0));
  const SixBarPose deployed = animation.PoseAt(animation.TimeAt(1.0));
  const Theta1Interval& interval = animation.feasible_theta1();
  const GrashofClass grashof = ClassifyFourBar(animation.geometry());
  const GrublerCount grubler;
  // the rope must route at every instant, checked before a word of the report is printed
  double rope_from_mm = 0, rope_to_mm = 0;
  if (scene.rope.present) {
    constexpr int kRopeSamples = 400;
    for (int i = 0; i <= kRopeSamples; ++i) {
      const RopeState rope = RopeStateAt(scene, animation, animation.TimeAt(static_cast<double>(i) / kRopeSamples));
      if (i == 0) rope_from_mm = rope.loop_length_mm;
      if (i == kRopeSamples) rope_to_mm = rope.loop_length_mm;
    }
  }
  // the ring over the drive and its mobility by rank, before printing
  std::string ring_report;
  if (scene.ring.present) {
    std::vector<double> times;
    for (int i = 0; i <= 40; ++i) times.push_back(animation.TimeAt(i / 40.0));
    const RingRun run = SolveRing(scene, animation, times);
    KinematicSolver solver(
        BuildSevenBar(*animation.ring(), SevenBarTopology::kClosedRing, animation.ring()->stowed_deg));
    const MobilityReport mobility = solver.AnalyzeMobility(solver.InitialState(), 0.0);
    if (mobility.mobility != scene.ring.mobility.value) {
      throw InputError(scene.ring.mobility.loc,
                       "the seven-bar ring's Jacobian has rank " + std::to_string(mobility.rank_without_drivers) +
                           " of " + CountText(mobility.coordinates, "coordinate") + ": mobility " +
                           std::to_string(mobility.mobility) + ", not the " +
                           std::to_string(scene.ring.mobility.value) + " the scene expects");
    }
    double spread = 0;
    for (const RingSample& sample : run.samples) {
      for (double lag : sample.out_of_step_deg) spread = std::max(spread, std::abs(lag));
    }
    ring_report = "  seven-bar ring: " + CountText(scene.layout.ribs.value, "loop") + ", " +
                  CountText(mobility.coordinates, "coordinate") + ", " +
                  CountText(mobility.constraint_rows, "joint equation") + ": Kutzbach " +
                  std::to_string(mobility.kutzbach) + ", rank " + std::to_string(mobility.rank_without_drivers) +
                  ", mobility " + std::to_string(mobility.mobility) + " (" +
                  std::to_string(mobility.redundant_constraints) + " redundant)\n" +
                  "  seven-bar sliders " + Fixed(run.samples.front().slider_mm.front(), 3) + " -> " +
                  Fixed(run.samples.back().slider_mm.front(), 3) + " mm; ribs out of step by at most " +
                  Fixed(spread, 6) + " deg" +
                  (scene.ring.perturbations.empty() ? "" : " (perturbed, the ring opened at rib 0)") + "\n";
  }
  std::printf("%s: ok: %s, %s (%s drawn), %s\n", scene.path.c_str(), CountText(scene.layout.ribs.value, "rib").c_str(),
              CountText(scene.parts.size(), "part").c_str(), CountText(triangles, "triangle").c_str(),
              CountText(scene.views.size(), "view").c_str());
  const DriveDesc& drive = scene.drive;
  const bool shaped = drive.profile.value != "constant" || drive.hold_stowed_s.value > 0 || drive.hold_deployed_s.value > 0;
  const std::string shape = !shaped ? std::string()
                                    : " (" + drive.profile.value + " over " + Fixed(drive.t_start_s.value, 2) + ".." +
                                          Fixed(drive.t_end_s.value, 2) + " s, held " +
                                          Fixed(drive.hold_stowed_s.value, 2) + " s stowed and " +
                                          Fixed(drive.hold_deployed_s.value, 2) + " s deployed)";
  std::printf("  drive: %s over t %s..%s s%s: theta1 %s -> %s deg\n", drive.driver.value.c_str(),
              Fixed(animation.TimeAt(0.0), 2).c_str(), Fixed(animation.TimeAt(1.0), 2).c_str(), shape.c_str(),
              Fixed(stowed.theta1_rad / kDeg, 3).c_str(), Fixed(deployed.theta1_rad / kDeg, 3).c_str());
  if (interval.full_turn) {
    std::printf("  feasible theta1: every angle (the linkage closes all the way round)\n");
  } else {
    std::printf("  feasible theta1: [%s, %s] deg\n    below: %s\n    above: %s\n",
                Fixed(interval.lo_rad / kDeg, 3).c_str(), Fixed(interval.hi_rad / kDeg, 3).c_str(),
                interval.lo_limit.c_str(), interval.hi_limit.c_str());
  }
  std::printf("  mobility %d (Grubler 3 (%d - 1) - 2 * %d - %d); four-bar %s (s + l = %s, p + q = %s mm)\n",
              grubler.Mobility(), grubler.links, grubler.lower_pairs, grubler.higher_pairs,
              grashof.name.c_str(), Fixed(grashof.s_plus_l_mm, 2).c_str(),
              Fixed(grashof.p_plus_q_mm, 2).c_str());
  for (const SixBarSingularity& singular : FindSingularities(interval)) {
    std::printf("  %s at theta1 = %s deg\n", singular.kind.c_str(), Fixed(singular.theta1_rad / kDeg, 3).c_str());
  }
  if (scene.rope.present) {
    const double take_up = rope_from_mm - rope_to_mm;
    std::printf("  rope: loop %s -> %s mm, the motor winds in %s mm (%s turns of the %s mm drum)\n",
                Fixed(rope_from_mm, 3).c_str(), Fixed(rope_to_mm, 3).c_str(),
                Fixed(take_up, 3).c_str(),
                Fixed(take_up / scene.rope.drum_radius_mm.value / (2 * M_PI), 3).c_str(),
                Fixed(scene.rope.drum_radius_mm.value, 1).c_str());
  }
  std::fputs(ring_report.c_str(), stdout);
  std::printf("  rocker (rib) %s -> %s deg, theta0 %s -> %s deg, x %s -> %s mm\n",
              Fixed(stowed.rocker_rad / kDeg, 2).c_str(), Fixed(deployed.rocker_rad / kDeg, 2).c_str(),
              Fixed(stowed.theta0_rad / kDeg, 2).c_str(), Fixed(deployed.theta0_rad / kDeg, 2).c_str(),
              Fixed(stowed.x_mm, 2).c_str(), Fixed(deployed.x_mm, 2).c_str());
  PrintReflectorReport(scene, animation);
  return 0;
}

int RunSolve(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl solve SCENE [--csv FILE|-] [--samples N]\n"
      "\n"
      "Solves the six-bar over the drive and writes positions, velocities and accelerations as CSV,\n"
      "to FILE or standard output (with no --csv, or --csv -; a device or FIFO is written through):\n"
      "every [drive] sample_interval_s (the thesis's run: t = 0, 0.05, ..., 8 s), or N samples\n"
      "evenly spaced with --samples. Columns: t_s, theta1_deg, theta2_deg,\n"
      "theta3_deg, theta0_deg (App. A.3's output angle), x_mm, x_dot_mm_s, x_ddot_mm_s2,\n"
      "theta0_dot_deg_s, theta0_ddot_deg_s2, transmission_deg, p2..p6 x and y in mm (thesis frame:\n"
      "p1 at the origin, slider on +x, +y up), rocker_deg (the rocker's and rib's direction),\n"
      "rib_moment_Nmm and crank_torque_Nmm (the [load] rib's weight and the torque at p1 that\n"
      "holds it, by virtual work), for a slider drive slider_force_N (the pull that holds it), and\n"
      "with a [rope] table rope_loop_mm and rope_speed_mm_s (negative: the motor winds rope in).\n";
  const ParsedArgs parsed = ParseArgs(args, {{"--csv", true, ""}, {"--samples", true, ""}}, "solve");
  if (WantsHelp(parsed, kHelp)) return 0;
  const SceneDesc scene = LoadScene(SceneArgument(parsed, "solve", false));
  const AntennaAnimation animation(scene);
  // the scene's own samples (every sample_interval_s from t_start_s), or N evenly over the drive
  std::vector<double> times = SceneSampleTimes(scene, animation);
  if (parsed.Has("--samples") && !animation.release()) {
    const int n = ParseInt("--samples", parsed.Get("--samples"), 2, 1000000);
    times.clear();
    for (int i = 0; i < n; ++i) times.push_back(animation.TimeAt(static_cast<double>(i) / (n - 1)));
  }
  return WriteCsv(parsed, SceneData(scene, animation, times).Csv());
}

int RunPlot(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl plot SCENE [--out DIR]\n"
      "\n"
      "Plots the scene's kinematics over its drive as PNG and SVG (vector, for reports), with the\n"
      "data behind each as CSV, under DIR (default out/<scene name>/): plots/<name>.png|.svg and\n"
      "data/<name>.csv, and updates manifest.json. Plots: x against theta0 (thesis Fig. 3.3), the\n"
      "MATLAB listing's velocity, link-length and acceleration plots (App. A.3), the crank torque\n"
      "that holds one rib (Fig. 3.12), and with a [ring] the seven-bar slider's position and velocity\n"
      "(Figs 4.5, 4.6), with a [rope] the rope's speed. Diagrams of the six-bar at the drive's\n"
      "midpoint: its configuration (Fig. 3.1) and its dimensions (Fig. 3.2), and with a [rope] the\n"
      "rope loop (Fig. A.1) and one span's angles and lengths (Fig. A.2), with a [ring] the seven-bar's\n"
      "configuration between two ribs (Fig. 4.1), their points as CSV. A torsion-spring scene: the\n"
      "ribs' angles, rope tensions and energy against time (ch. 5).\n";
  const ParsedArgs parsed = ParseArgs(args, {{"--out", true, ""}}, "plot");
  if (WantsHelp(parsed, kHelp)) return 0;
  const SceneDesc scene = LoadScene(SceneArgument(parsed, "plot", false));
  const AntennaAnimation animation(scene);
  std::size_t count = 0;
  const std::vector<PlotFile> files = PlotFiles(scene, animation, &count);
  OutputFolder out(parsed.Has("--out") ? parsed.Get("--out") : (fs::path("out") / scene.name.value).string());
  // into a render's folder: its manifest's fields and status stay (so --resume still works), and
  // only the plots' entries are new; the render's files keep their recorded size and hash
  OutputFolder::Fields fields = {{"unfurl", JsonString(UNFURL_VERSION)}, {"scene", JsonString(scene.path)}};
  std::string status = "complete";
  if (out.earlier() != nullptr && !out.earlier()->fields.empty()) {
    fields = out.earlier()->fields;
    const std::vector<std::string> earlier_status = JsonStrings(out.earlier()->Field("status"));
    if (!earlier_status.empty()) status = earlier_status.front();
  }
  out.Begin(fields, [&](const std::string& path) {
    return std::any_of(files.begin(), files.end(), [&](const PlotFile& f) { return f.path == path; });
  });
  {
    ManifestOnFailure on_failure(&out, &fields, status == "complete" ? "failed" : status);
    for (const PlotFile& f : files) out.Write(f.path, f.bytes, f.meta);
  }
  out.WriteManifest(fields, status);
  std::printf("%s: %s (PNG and SVG) with their data (CSV) and manifest.json\n", out.root().c_str(),
              CountText(count, "plot").c_str());
  return 0;
}

int RunAssets(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl assets [--out DIR]\n"
      "\n"
      "Builds the thesis's parametric parts (hub, base plate, ribs, six-bar links, slider, guide;\n"
      "the seven-bar ring's spider, guide, stages and rod; the torsion-spring release's ribs,\n"
      "spring, bush, bracket, fixture plate, pulley, hub and feed horn)\n"
      "from its dimensions and writes each as binary glTF (DIR/<part>.glb, default assets/),\n"
      "through assimp's exporter: the same path a user's CAD export is read through.\n";
  const ParsedArgs parsed = ParseArgs(args, {{"--out", true, ""}}, "assets");
  if (WantsHelp(parsed, kHelp)) return 0;
  if (!parsed.positional.empty()) throw InputError("'unfurl assets' takes no file, only --out DIR");
  const std::string dir = parsed.Get("--out", "assets");
  CreateDirectories(dir);
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    const std::string path = (fs::path(dir) / (part.file_stem + ".glb")).string();
    const std::vector<std::uint8_t> bytes = ExportGlb(part.mesh);
    WriteFileAtomically(path, bytes);
    std::printf("%s: %s, %s (body %s)\n", path.c_str(), CountText(part.mesh.triangle_count(), "triangle").c_str(),
                CountText(bytes.size(), "byte").c_str(), part.body.c_str());
  }
  return 0;
}

int RunAssemble(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl assemble DIR... --out DIR [--video mp4|gif|none]\n"
      "\n"
      "Merges the output folders of one render split across jobs (`unfurl render --shard K/N` or\n"
      "--frames A:B) into one: every file each folder's manifest.json lists, checked against its\n"
      "size and SHA-256, then the manifest and, when every frame is there, the contact sheet and the\n"
      "video (the render's own setting unless --video says otherwise). The folders must come from the\n"
      "same scene, size, samples and renderer; a frame missing from all of them, or two different\n"
      "files of one name, is an error.\n";
  const ParsedArgs parsed = ParseArgs(args, {{"--out", true, ""}, {"--video", true, ""}}, "assemble");
  if (WantsHelp(parsed, kHelp)) return 0;
  if (parsed.positional.empty()) throw InputError("'unfurl assemble' needs the render folders to merge");
  if (!parsed.Has("--out")) throw InputError("'unfurl assemble' needs --out DIR");
  const std::string out_dir = parsed.Get("--out");
  if (parsed.Has("--video")) ParseVideoFormat("--video", parsed.Get("--video"));  // checked before any file is written

  struct Part {
    std::string dir;
    Manifest manifest;
  };
  std::vector<Part> parts;
  for (const std::string& dir : parsed.positional) {
    const fs::path manifest = fs::path(dir) / "manifest.json";
    std::error_code ec;
    if (!fs::is_regular_file(manifest, ec)) {
      throw InputError(SourceLoc{dir, 0, 0}, "no manifest.json: not the output folder of an unfurl render");
    }
    parts.push_back({dir, ReadManifest(manifest.string())});
    const std::string status = parts.back().manifest.Field("status");
    if (!status.empty() && status != "\"complete\"") {
      throw InputError(SourceLoc{manifest.string(), 0, 0}, "the render there did not finish (status " + status +
                                                               "): finish it with --resume first");
    }
  }
  // one render: the same scene, settings and renderer in every part
  const Manifest& first = parts.front().manifest;
  // (the inputs a manifest of an older unfurl did not record are compared where recorded)
  const std::vector<std::string> optional_keys = {"mesh_sha256", "png_level", "deviation", "video", "views", "fxaa"};
  for (const std::string key : {"unfurl", "scene_sha256", "renderer", "size", "msaa", "frames", "fps", "mesh_sha256",
                                "png_level", "deviation", "video", "views", "fxaa"}) {
    const bool optional = std::find(optional_keys.begin(), optional_keys.end(), key) != optional_keys.end();
    if (first.Field(key).empty() && !optional) {
      throw InputError(SourceLoc{(fs::path(parts.front().dir) / "manifest.json").string(), 0, 0},
                       std::string("no \"") + key + "\": not the manifest of an unfurl render");
    }
    for (const Part& part : parts) {
      if (part.manifest.Field(key) != first.Field(key)) {
        throw InputError(SourceLoc{(fs::path(part.dir) / "manifest.json").string(), 0, 0},
                         std::string("\"") + key + "\" is " + part.manifest.Field(key) + ", " + parts.front().dir +
                             " has " + first.Field(key) + ": not parts of one render");
      }
    }
  }
  const int frames = std::atoi(first.Field("frames").c_str());

  // every file as its manifest says, one file a name
  struct Source {
    std::string dir;
    OutputFolder::Entry entry;
  };
  std::vector<Source> sources;
  for (const Part& part : parts) {
    for (const OutputFolder::Entry& e : part.manifest.files) {
      if (e.path.rfind("video/", 0) == 0) continue;  // made again from the merged frames
      if (e.path.find("..") != std::string::npos) {
        throw InputError(SourceLoc{(fs::path(part.dir) / "manifest.json").string(), 0, 0}, "path '" + e.path + "' leaves the folder");
      }
      bool seen = false;
      for (const Source& s : sources) {
        if (s.entry.path != e.path) continue;
        seen = true;
        if (s.entry.sha256 != e.sha256) {
          throw InputError(SourceLoc{(fs::path(part.dir) / e.path).string(), 0, 0},
                           "differs from " + (fs::path(s.dir) / e.path).string() + ": not parts of one render");
        }
      }
      if (!seen) sources.push_back({part.dir, e});
    }
  }
  // a frame of every view at every index
  std::vector<std::string> views;
  for (const Source& s : sources) {
    if (JsonStringField(s.entry.meta, "kind") != "frame") continue;
    const std::string view = JsonStringField(s.entry.meta, "view");
    if (std::find(views.begin(), views.end(), view) == views.end()) views.push_back(view);
  }
  std::sort(views.begin(), views.end());
  for (const std::string& view : views) {
    for (int i = 0; i < frames; ++i) {
      const std::string path = "frames/" + FrameName(view, i);
      const bool found = std::any_of(sources.begin(), sources.end(), [&](const Source& s) { return s.entry.path == path; });
      if (!found) {
        throw InputError(path + " is in none of the " + CountText(parts.size(), "folder") +
                         ": a shard or range is missing (each view has " + CountText(frames, "frame") + ")");
      }
    }
  }

  std::vector<std::pair<std::string, std::string>> fields;
  for (const auto& field : first.fields) {
    if (field.first != "selection") fields.push_back(field);
  }
  // every source as its manifest says before the first file is written (a damaged one is bad
  // input, and leaves the output folder as it was); read again, and checked again, to copy it
  auto verified = [](const Source& s) {
    const fs::path from = fs::path(s.dir) / s.entry.path;
    std::vector<std::uint8_t> bytes = ReadFileBytes(from.string());
    if (bytes.size() != s.entry.bytes || Sha256Hex(bytes) != s.entry.sha256) {
      throw InputError(SourceLoc{from.string(), 0, 0}, "does not match its manifest's size and SHA-256: damaged, or changed since");
    }
    return bytes;
  };
  for (const Source& s : sources) verified(s);
  OutputFolder out(out_dir);
  out.Begin(fields, [](const std::string&) { return true; });  // the merged render replaces what was there
  ManifestOnFailure on_failure(&out, &fields);
  for (const Source& s : sources) out.Write(s.entry.path, verified(s), s.entry.meta);
  WriteContactSheet(&out, views, frames);
  const std::string recorded = JsonStringField("{" + JsonFields(first.fields) + "}", "video");
  const std::string video_name = parsed.Has("--video") ? parsed.Get("--video") : (recorded.empty() ? "mp4" : recorded);
  const std::optional<VideoFormat> format = ParseVideoFormat("--video", video_name);
  std::string videos;
  if (format && frames > 1) {
    videos = MakeVideos(&out, views, frames, std::atof(first.Field("fps").c_str()), *format);
  }
  out.WriteManifest(fields);
  on_failure.Disarm();
  std::printf("%s: %s from %s (%s, %s each) and manifest.json\n", out.root().c_str(),
              CountText(sources.size(), "file").c_str(), CountText(parts.size(), "folder").c_str(),
              CountText(views.size(), "view").c_str(), CountText(frames, "frame").c_str());
  std::fputs(videos.c_str(), stdout);
  return 0;
}

}  // namespace unfurl
