// The subcommands: each reads its arguments, runs the stages in data-flow order and writes its
// outputs through output/, so that bad input is found before any file is written.
#include "app/commands.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <iterator>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "animate/antenna_animation.h"
#include "animate/colormap.h"
#include "plot/overlay.h"
#include "reflector/surface_accuracy.h"
#include "app/cli.h"
#include "app/frame_pipeline.h"
#include "assets/mesh_io.h"
#include "assets/thesis_parts.h"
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
std::vector<ViewDesc> SelectViews(const SceneDesc& scene, const ParsedArgs& parsed) {
  if (!parsed.Has("--view")) return scene.views;
  const std::string name = parsed.Get("--view");
  std::vector<std::string> names;
  for (const ViewDesc& view : scene.views) {
    if (view.name.value == name) return {view};
    names.push_back(view.name.value);
  }
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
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
  if (parsed.Has("--msaa")) options.msaa = ParseInt("--msaa", parsed.Get("--msaa"), 1, 16);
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

std::string Fixed(double value, int digits) {
  // a value that rounds to zero prints as 0, never -0
  if (std::abs(value) < 0.5 * std::pow(10.0, -digits)) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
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
  std::fprintf(stderr, "stats: %d frames and %d drawn in all (figures included); %s\n", frames, gl.drawn,
               pipelined ? "PNG encode and write on a second thread, beside the GL thread" : "one thread");
  std::fprintf(stderr, "  %-18s %9s %9s %7s\n", "stage", "total s", "ms/frame", "share");
  for (const auto& stage : stages) {
    std::fprintf(stderr, "  %-18s %9.3f %9.2f %6.1f %%\n", stage.first, stage.second,
                 gl.drawn > 0 ? 1000.0 * stage.second / gl.drawn : 0.0, sum > 0 ? 100.0 * stage.second / sum : 0.0);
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
    "                     [--png-level L] [--deviation] [--stats] [--gl osmesa|egl]\n"
    "\n"
    "Solves the scene's mechanism over its drive and writes, under DIR (default out/<scene name>/):\n"
    "  frames/<view>_NNNNN.png          N frames evenly spaced in time, stowed to deployed\n"
    "  figures/{stowed,half,deployed}_<view>.png\n"
    "  plots/<name>.png|.svg, data/<name>.csv   the plots and diagrams `unfurl plot` writes\n"
    "  video/<view>.mp4                 with ffmpeg, once every frame is there (--video gif|none)\n"
    "  manifest.json                    every file written, with its size and SHA-256\n"
    "SCENE defaults to scenes/six_bar.toml. --size, --frames, --msaa and --png-level override the\n"
    "scene's [render] table; --view renders one of its views only. --deviation colours the reflector\n"
    "by its axial deviation from the design paraboloid, with a colour bar (viridis, 0 to the deployed\n"
    "peak or [reflector] deviation_range_mm). --png-level 0..9 is the PNGs' zlib level (default 1,\n"
    "the fastest; higher levels give smaller files, slower). --stats prints to stderr, after the run,\n"
    "the wall time of each stage summed over the frames, their shares, frames per second and the\n"
    "peak memory. --gl egl renders through EGL instead of OSMesa (Mesa >= 25.1 has no OSMesa; EGL\n"
    "also reaches a GPU). --fps F: as many frames as the timeline holds at F, and the video's rate.\n"
    "Long renders: progress on stderr (--quiet: none); Ctrl-C stops with every written frame whole,\n"
    "and --resume keeps the frames the manifest vouches for and draws the rest. --frames A:B draws\n"
    "frames A..B-1 of N, --shard K/N every N-th from K (K from 0); `unfurl assemble` merges the\n"
    "parts. Exit 130 when stopped.\n";

// the rope at time t; a routing that fails (a slider past its fixed pulleys, pulleys that touch)
// is blamed on the [rope] table with the instant
RopeState RopeStateAt(const SceneDesc& scene, const AntennaAnimation& animation, double t_s) {
  const RopeState state = RopeAt(RopeLayoutOf(scene), SliderPinRadius(animation.PoseAt(t_s),
                                                                    scene.layout.p1_radius_mm.value));
  if (!state.ok()) {
    throw InputError(scene.rope.loc, "rope cannot be routed at t = " + Fixed(t_s, 3) + " s: " + state.detail);
  }
  return state;
}

// The ring solved at the given instants, with the scene's perturbations (the ring then opened at
// rib 0, docs/seven-bar.md). Throws InputError at the [ring] line for a design that cannot work.
RingRun SolveRing(const SceneDesc& scene, const AntennaAnimation& animation, const std::vector<double>& times) {
  const SevenBarParams& params = *animation.ring();
  const bool perturbed = !scene.ring.perturbations.empty();
  KinematicModel model =
      BuildSevenBar(params, perturbed ? SevenBarTopology::kOpenAtRib0 : SevenBarTopology::kClosedRing,
                    params.stowed_deg);
  for (const RingPerturbationDesc& desc : scene.ring.perturbations) {
    JointPerturbation perturbation;
    perturbation.joint = desc.joint.value;
    perturbation.kind = desc.kind.value == "point_shift" ? PerturbationKind::kPointShift : PerturbationKind::kAxisTilt;
    perturbation.direction_F = desc.direction.value;
    perturbation.amount = desc.amount.value;
    const std::vector<std::string> problems = PerturbJoints({perturbation}, &model);
    if (!problems.empty()) throw InputError(desc.joint.loc, problems.front());
  }
  std::vector<RibDriveSample> drive;
  for (double t : times) {
    const SixBarSolution motion = animation.MotionAt(t);
    drive.push_back({t, 180.0 - motion.pose.rocker_rad / kDeg, -motion.rates.theta0_dot / kDeg});
  }
  RingRun run = RunSevenBar(model, params, drive);
  if (!run.problems.empty()) throw InputError(scene.ring.loc, "seven-bar ring: " + run.problems.front());
  for (const RingSample& sample : run.samples) {
    if (!sample.result.ok()) {
      throw InputError(scene.ring.loc, "seven-bar ring does not close at t = " + Fixed(sample.t_s, 3) +
                                           " s: " + sample.result.detail);
    }
    if (!sample.stroke_faults.empty()) throw InputError(scene.ring.loc, sample.stroke_faults.front());
  }
  if (run.samples.size() < times.size()) {
    throw InputError(scene.ring.loc, "seven-bar ring: the solve stopped after " +
                                         std::to_string(run.samples.size()) + " samples");
  }
  return run;
}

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
    std::printf("  reflector: the gore of %s on every gore, %zu vertices, at most %s mm off the gores' surface\n",
                scene.reflector.gore_file.value.c_str(), reflector.bound_gore()->mesh.vertex_count(),
                Fixed(reflector.bound_gore()->max_offset_mm, 3).c_str());
  }
  std::fputs(FormatSurfaceAccuracyReport(report).c_str(), stdout);
}

// `check` for a torsion-spring scene: the spring, the release's events and how it ends
void PrintReleaseReport(const SceneDesc& scene, const AntennaAnimation& animation) {
  const ReleaseResult& release = *animation.release();
  const ReleaseFixture& fixture = animation.release_fixture();
  const SpringFigures spring = TorsionSpringRate(fixture.ribs.front().spring);
  std::printf("%s: ok: %d ribs, %zu parts, %zu view%s\n", scene.path.c_str(), scene.layout.ribs.value,
              scene.parts.size(), scene.views.size(), scene.views.size() == 1 ? "" : "s");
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
  std::printf("  release at t = %s s; %d of %zu ribs latched, the last at t = %s s; peak rope tension %s N\n",
              Fixed(fixture.settings.t_release_s, 3).c_str(), latched, fixture.ribs.size(),
              Fixed(last_latch, 3).c_str(), Fixed(peak, 3).c_str());
  std::printf("  %zu events, %d steps (%d rejected)\n", release.events.size(), release.steps_accepted,
              release.steps_rejected);
  PrintReflectorReport(scene, animation);
}

// the CSV to --csv FILE (atomically) or to standard output
int WriteCsv(const ParsedArgs& parsed, const std::string& csv) {
  if (!parsed.Has("--csv")) {
    std::fputs(csv.c_str(), stdout);
    return 0;
  }
  const std::string path = parsed.Get("--csv");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) CreateDirectories(parent.string());
  WriteFileAtomically(path, std::vector<std::uint8_t>(csv.begin(), csv.end()));
  std::printf("%s: %ld samples\n", path.c_str(), static_cast<long>(std::count(csv.begin(), csv.end(), '\n')) - 1);
  return 0;
}

// the release as CSV: per sample t_s, payout_mm, and per rib its angle, rate, rope tension,
// spring torque, energy and whether it is latched (issue's column names)
std::string ReleaseCsv(const ReleaseResult& release) {
  const std::size_t ribs = release.samples.front().ribs.size();
  std::string csv = "t_s,payout_mm";
  for (std::size_t i = 0; i < ribs; ++i) {
    const std::string r = std::to_string(i);
    csv += ",rib" + r + "_deg,rib" + r + "_rate_deg_s,rope" + r + "_N,spring" + r + "_Nmm,energy" + r +
           "_Nmm,latched" + r;
  }
  csv += "\n";
  for (const ReleaseSample& sample : release.samples) {
    csv += Fixed(sample.t_s, 6) + "," + Fixed(sample.payout_mm, 6);
    for (const RibSample& rib : sample.ribs) {
      for (double v : {rib.angle_deg, rib.rate_deg_s, rib.rope_N, rib.spring_Nmm, rib.energy_Nmm}) {
        if (!std::isfinite(v)) throw SystemError("solve", "a non-finite value in the release at t = " + Fixed(sample.t_s, 3));
        csv += "," + Fixed(v, 6);
      }
      csv += rib.latched ? ",1" : ",0";
    }
    csv += "\n";
  }
  return csv;
}

// the scene's [load] as the statics' rib
RibLoad RibLoadOf(const SceneDesc& scene) {
  RibLoad load;
  load.gravity = scene.load.gravity.value;
  load.mass_kg = scene.load.rib_mass_kg.value;
  load.cg_distance_mm = scene.load.rib_cg_mm.value;
  load.cg_angle_rad = scene.load.rib_cg_angle_deg.value * kDeg;
  load.g_m_s2 = scene.load.g_m_s2.value;
  return load;
}

// the instants `solve` and `plot` sample: every [drive] sample_interval_s from the drive's start
std::vector<double> SceneSampleTimes(const SceneDesc& scene, const AntennaAnimation& animation) {
  const double t0 = animation.TimeAt(0.0), t1 = animation.TimeAt(1.0);
  const double step = scene.drive.sample_interval_s.value;
  const int samples = static_cast<int>(std::floor((t1 - t0) / step + 1e-9)) + 1;
  std::vector<double> times;
  for (int i = 0; i < samples; ++i) times.push_back(std::min(t1, t0 + i * step));
  return times;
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

// One video a view from its frames on disk, frames/<view>_NNNNN.png, through ffmpeg, then the
// manifest again with them. No ffmpeg: a warning, and the frames stand. ffmpeg failing: its
// message, exit 3, the frames and their manifest kept.
void MakeVideos(OutputFolder* out, const std::vector<std::string>& view_names, int frames, double fps,
                VideoFormat format, const std::vector<std::pair<std::string, std::string>>& fields) {
  const std::string ffmpeg = FindFfmpeg();
  if (ffmpeg.empty()) {
    Warn(SourceLoc{}, "ffmpeg is not installed (Debian: ffmpeg): no video made; the frames are in " + out->root() +
                          "/frames");
    return;
  }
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
    std::printf("%s/%s: %d frames at %s frames/s\n", out->root().c_str(), path.c_str(), frames, JsonNumber(fps).c_str());
  }
  out->WriteManifest(fields);
}

}  // namespace

namespace {

// A scene's plots and diagrams as files (defined with the plots, below)
struct PlotFile {
  std::string path;
  std::vector<std::uint8_t> bytes;
  std::string meta;
};
std::vector<PlotFile> PlotFiles(const SceneDesc& scene, const AntennaAnimation& animation, std::size_t* count);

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

// the files an earlier run's manifest lists that are still on disk as it says (size and hash)
std::vector<OutputFolder::Entry> VerifiedEarlierFiles(const Manifest& manifest, const std::string& root) {
  std::vector<OutputFolder::Entry> good;
  for (const OutputFolder::Entry& e : manifest.files) {
    const fs::path full = fs::path(root) / e.path;
    std::error_code ec;
    if (e.path.find("..") != std::string::npos || !fs::is_regular_file(full, ec) ||
        fs::file_size(full, ec) != e.bytes) {
      continue;
    }
    if (Sha256Hex(ReadFileBytes(full.string())) == e.sha256) good.push_back(e);
  }
  return good;
}

}  // namespace

int RunRender(const std::vector<std::string>& args) {
  const std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  // --pipeline-depth is for tests and measurements, not in --help: 0 encodes and writes on the GL
  // thread (the serial reference), 1 or more lets that many frames wait for the writer thread
  const ParsedArgs parsed = ParseArgs(args,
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
                                       {"--png-level", true, ""},
                                       {"--deviation", false, ""},
                                       {"--stats", false, ""},
                                       {"--gl", true, ""},
                                       {"--pipeline-depth", true, ""}},
                                      "render");
  if (WantsHelp(parsed, kRenderHelp)) return 0;

  // every input is read and checked before the first file is written
  const SceneDesc scene = LoadScene(SceneArgument(parsed, "render", true));
  const RenderOptions options = ReadRenderOptions(scene, parsed);
  const PngOptions png = ReadPngOptions(scene, parsed);
  const int depth = parsed.Has("--pipeline-depth") ? ParseInt("--pipeline-depth", parsed.Get("--pipeline-depth"), 0, 8)
                                                   : kPipelineDepth;
  const std::vector<ViewDesc> views = SelectViews(scene, parsed);
  AntennaAnimation animation(scene);
  ApplyDeviationFlag(parsed, scene, &animation);
  const std::string out_dir =
      parsed.Has("--out") ? parsed.Get("--out") : (fs::path("out") / scene.name.value).string();

  // the timeline: N frames evenly spaced from stowed to deployed; with an fps, as many as the
  // duration holds at that rate (and the video plays at it), else [render] frames
  const double duration_s = animation.TimeAt(1.0) - animation.TimeAt(0.0);
  const double fps = parsed.Has("--fps") ? ParseDouble("--fps", parsed.Get("--fps"), 1e-3, 1000.0) : scene.render.fps.value;
  const std::string frames_arg = parsed.Get("--frames", "");
  const bool frames_is_range = frames_arg.find(':') != std::string::npos;
  FrameSelection sel;
  if (parsed.Has("--frames") && !frames_is_range) {
    sel.count = ParseInt("--frames", frames_arg, 1, 100000);
  } else if (fps > 0) {
    sel.count = static_cast<int>(std::min(100000.0, std::round(duration_s * fps) + 1));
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
  const bool want_video = video_name != "none";
  const VideoFormat video_format = want_video ? ParseVideoFormat("--video", video_name) : VideoFormat::kMp4;
  const std::string scene_sha256 = Sha256Hex(ReadFileBytes(scene.path));
  const std::string size_text = std::to_string(options.width) + "x" + std::to_string(options.height);

  // --resume: what an earlier run of the same render left, checked file by file
  std::vector<OutputFolder::Entry> done_files;
  if (parsed.Has("--resume")) {
    const std::string earlier = (fs::path(out_dir) / "manifest.json").string();
    std::error_code ec;
    if (fs::exists(earlier, ec)) {
      const Manifest m = ReadManifest(earlier);
      const std::pair<const char*, std::string> same[] = {
          {"scene_sha256", JsonString(scene_sha256)}, {"size", JsonString(size_text)},
          {"msaa", std::to_string(options.msaa)}, {"frames", std::to_string(frames)}};
      for (const auto& [key, value] : same) {
        if (m.Field(key) != value) {
          throw InputError(SourceLoc{earlier, 0, 0}, std::string("--resume: made with ") + key + " " + m.Field(key) +
                                                         ", this render has " + value +
                                                         "; render without --resume to start again");
        }
      }
      done_files = VerifiedEarlierFiles(m, out_dir);
    }
  }
  OutputFolder out(out_dir);
  // a file --resume found whole is kept as it is, and listed again
  auto already_done = [&](const std::string& path) {
    for (const OutputFolder::Entry& e : done_files) {
      if (e.path != path) continue;
      out.Record(e);
      return true;
    }
    return false;
  };
  Renderer renderer(options);
  const double aspect = static_cast<double>(options.width) / options.height;
  StageTimes times;
  StopOnSignal stop;
  // a test's stand-in for Ctrl-C: the run stops itself after this many frames
  const char* stop_after_env = std::getenv("UNFURL_TEST_STOP_AFTER_FRAMES");
  const int stop_after = stop_after_env != nullptr ? std::atoi(stop_after_env) : -1;
  // the views that animate: a figures_only view (a close-up) gives its [[figure]]s alone
  std::vector<ViewDesc> animated;
  std::copy_if(views.begin(), views.end(), std::back_inserter(animated),
               [](const ViewDesc& v) { return !v.figures_only.value; });
  const int selected = sel.selected() * static_cast<int>(animated.size());
  Progress progress(out.root(), selected, parsed.Has("--quiet") ? ProgressMode::kQuiet : ProgressMode::kAuto);
  int submitted = 0, written_new = 0;
  const std::chrono::steady_clock::time_point loop_start = std::chrono::steady_clock::now();
  // the GL thread renders frame i + 1 while the writer thread encodes and writes frame i
  FramePipeline pipeline(&out, png, depth);
  for (const ViewDesc& view : animated) {
    if (stop.requested()) break;
    const ViewCamera cameras = animation.CameraFor(view, aspect, ColorBarReserve(animation, options));
    const std::string& name = view.name.value;
    auto meta = [&](const char* kind, double t, int frame, const char* state) {
      std::vector<std::pair<std::string, std::string>> fields = {{"kind", JsonString(kind)}, {"view", JsonString(name)}};
      if (frame >= 0) fields.emplace_back("frame", std::to_string(frame));
      if (state != nullptr) fields.emplace_back("state", JsonString(state));
      fields.emplace_back("t_s", JsonNumber(t));
      fields.emplace_back("deployed", JsonNumber(animation.DeployedFraction(t)));
      return JsonFields(fields);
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
    if (sel.whole()) out.RemoveStale("frames", name + "_");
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
  const double loop_s = SecondsSince(loop_start);
  progress.Finish();
  // the plots and their data beside the pictures, by the run that draws the figures
  if (sel.owns_figures() && !stop.requested()) {
    std::size_t count = 0;
    for (const PlotFile& f : PlotFiles(scene, animation, &count)) out.Write(f.path, f.bytes, f.meta);
  }
  std::vector<std::pair<std::string, std::string>> fields = {{"unfurl", JsonString(UNFURL_VERSION)},
                                                             {"scene", JsonString(scene.path)},
                                                             {"scene_sha256", JsonString(scene_sha256)},
                                                             {"renderer", JsonString(renderer.Description())},
                                                             {"size", JsonString(size_text)},
                                                             {"msaa", std::to_string(options.msaa)},
                                                             {"frames", std::to_string(frames)},
                                                             {"fps", JsonNumber(video_fps)},
                                                             {"video", JsonString(video_name)}};
  if (!sel.whole()) fields.emplace_back("selection", JsonString(sel.spec));
  out.WriteManifest(fields);
  if (stop.requested()) {
    std::fprintf(stderr,
                 "%s: stopped: %d frames written this run, each complete and in manifest.json; add --resume to the "
                 "same command to finish\n",
                 out.root().c_str(), written_new);
    return 130;  // 128 + SIGINT, as shells report an interrupted command
  }
  const std::string named = named_figures == 0 ? "" : ", " + std::to_string(named_figures) + " named figure" +
                                                         (named_figures == 1 ? "" : "s");
  if (animated.empty()) {
    // figures_only views alone (--view chose one): their figures, no frames
    std::printf("%s: %d named figure%s (%zu figures_only view%s, %s) and manifest.json\n", out.root().c_str(),
                named_figures, named_figures == 1 ? "" : "s", views.size(), views.size() == 1 ? "" : "s",
                size_text.c_str());
  } else if (sel.whole()) {
    std::printf("%s: %d frames and 3 figures per view (%zu view%s, %s)%s and manifest.json\n", out.root().c_str(),
                frames, animated.size(), animated.size() == 1 ? "" : "s", size_text.c_str(), named.c_str());
  } else {
    std::printf("%s: %d of %d frames per view (%s; %zu view%s, %s)%s%s and manifest.json\n", out.root().c_str(),
                sel.selected(), frames, sel.spec.c_str(), animated.size(), animated.size() == 1 ? "" : "s",
                size_text.c_str(), sel.owns_figures() ? ", 3 figures per view" : "", named.c_str());
  }
  if (parsed.Has("--stats")) {
    PrintStats(times, pipeline.times(), sel.selected() * static_cast<int>(animated.size()), SecondsSince(started),
               loop_s, depth > 0);
  }
  // the videos, from the frames on disk, once the whole animation is there
  if (sel.whole() && want_video && frames > 1 && !animated.empty()) {
    std::vector<std::string> names;
    for (const ViewDesc& view : animated) names.push_back(view.name.value);
    MakeVideos(&out, names, frames, video_fps, video_format, fields);
  }
  return 0;
}

int RunStill(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl still SCENE (--at FRACTION [--view NAME] | --figure NAME) [--size WxH] [--msaa S]\n"
      "                    [--png-level L] [--deviation] [--gl osmesa|egl] -o FILE.png\n"
      "\n"
      "Renders one picture at deployment FRACTION in [0, 1] (0 stowed, 0.5 halfway in time,\n"
      "1 deployed) from the scene's first view, or the one --view names. --deviation colours the\n"
      "reflector by its axial deviation, with a colour bar. --png-level 0..9 is the PNG's zlib level\n"
      "(default 1, the fastest; higher levels give smaller files, slower). --gl egl renders through\n"
      "EGL instead of OSMesa (Mesa >= 25.1 has no OSMesa; EGL also reaches a GPU). --figure NAME\n"
      "draws one of the scene's [[figure]]s, its view at its instant.\n";
  const ParsedArgs parsed = ParseArgs(args,
                                      {{"--at", true, ""},
                                       {"--view", true, ""},
                                       {"--size", true, ""},
                                       {"--msaa", true, ""},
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
  ViewDesc view = SelectViews(scene, parsed).front();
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
  Renderer renderer(options);
  const ViewCamera cameras = animation.CameraFor(view, static_cast<double>(options.width) / options.height,
                                                 ColorBarReserve(animation, options));
  const double t = animation.TimeAt(fraction);
  Image image;
  StageTimes times;
  RenderFrame(renderer, animation, t, cameras.At(t), view, &image, &times);
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) CreateDirectories(parent.string());
  WriteFileAtomically(path, EncodePng(image, png));
  std::printf("%s: %s at %.3f (t = %.3f s)\n", path.c_str(), view.name.value.c_str(), fraction,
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
                           " of " + std::to_string(mobility.coordinates) + " coordinates: mobility " +
                           std::to_string(mobility.mobility) + ", not the " +
                           std::to_string(scene.ring.mobility.value) + " the scene expects");
    }
    double spread = 0;
    for (const RingSample& sample : run.samples) {
      for (double lag : sample.out_of_step_deg) spread = std::max(spread, std::abs(lag));
    }
    ring_report = "  seven-bar ring: " + std::to_string(scene.layout.ribs.value) + " loops, " +
                  std::to_string(mobility.coordinates) + " coordinates, " +
                  std::to_string(mobility.constraint_rows) + " joint equations: Kutzbach " +
                  std::to_string(mobility.kutzbach) + ", rank " + std::to_string(mobility.rank_without_drivers) +
                  ", mobility " + std::to_string(mobility.mobility) + " (" +
                  std::to_string(mobility.redundant_constraints) + " redundant)\n" +
                  "  seven-bar sliders " + Fixed(run.samples.front().slider_mm.front(), 3) + " -> " +
                  Fixed(run.samples.back().slider_mm.front(), 3) + " mm; ribs out of step by at most " +
                  Fixed(spread, 6) + " deg" +
                  (scene.ring.perturbations.empty() ? "" : " (perturbed, the ring opened at rib 0)") + "\n";
  }
  std::printf("%s: ok: %d ribs, %zu parts (%zu triangles drawn), %zu view%s\n", scene.path.c_str(),
              scene.layout.ribs.value, scene.parts.size(), triangles, scene.views.size(),
              scene.views.size() == 1 ? "" : "s");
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
      "usage: unfurl solve SCENE [--csv FILE] [--samples N]\n"
      "\n"
      "Solves the six-bar over the drive and writes positions, velocities and accelerations as CSV,\n"
      "to FILE or standard output: every [drive] sample_interval_s (the thesis's run: t = 0, 0.05,\n"
      "..., 8 s), or N samples evenly spaced with --samples. Columns: t_s, theta1_deg, theta2_deg,\n"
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
  if (animation.release()) return WriteCsv(parsed, ReleaseCsv(*animation.release()));
  // the scene's own samples (every sample_interval_s from t_start_s), or N evenly over the drive
  std::vector<double> times = SceneSampleTimes(scene, animation);
  if (parsed.Has("--samples")) {
    const int n = ParseInt("--samples", parsed.Get("--samples"), 2, 1000000);
    times.clear();
    for (int i = 0; i < n; ++i) times.push_back(animation.TimeAt(static_cast<double>(i) / (n - 1)));
  }
  const int samples = static_cast<int>(times.size());
  std::string csv =
      "t_s,theta1_deg,theta2_deg,theta3_deg,theta0_deg,x_mm,x_dot_mm_s,x_ddot_mm_s2,"
      "theta0_dot_deg_s,theta0_ddot_deg_s2,transmission_deg,p2_x_mm,p2_y_mm,p3_x_mm,p3_y_mm,"
      "p4_x_mm,p4_y_mm,p5_x_mm,p5_y_mm,p6_x_mm,p6_y_mm,rocker_deg,rib_moment_Nmm,"
      "crank_torque_Nmm";
  // the slider's holding force is unbounded at the dead centre, where a crank drive may start
  const bool slider_drive = scene.drive.driver.value == "x";
  csv += slider_drive ? ",slider_force_N" : "";
  csv += scene.rope.present ? ",rope_loop_mm,rope_speed_mm_s" : "";
  // the seven-bar ring, solved at the same instants, warm-started sample to sample
  RingRun ring;
  if (scene.ring.present) {
    ring = SolveRing(scene, animation, times);
    const RingSample& first = ring.samples.front();
    for (std::size_t k = 0; k < first.rib_deg.size(); ++k) {
      csv += k < static_cast<std::size_t>(scene.layout.ribs.value) ? ",ring_rib" + std::to_string(k) + "_deg"
                                                                    : std::string(",ring_closure_deg");
    }
    for (std::size_t k = 0; k < first.slider_mm.size(); ++k) {
      csv += ",ring_slider" + std::to_string(k) + "_mm,ring_slider" + std::to_string(k) + "_mm_s";
    }
    csv += ",ring_out_of_step_deg";
  }
  csv += "\n";
  const RibLoad load = RibLoadOf(scene);
  for (int i = 0; i < samples; ++i) {
    const double t = times[static_cast<std::size_t>(i)];
    const SixBarSolution solution = animation.MotionAt(t);
    const SixBarPose& p = solution.pose;
    const SixBarRates& v = solution.rates;
    const SixBarStatics statics = SolveStatics(animation.geometry(), p.theta1_rad, load);
    const double row[] = {t,
                          p.theta1_rad / kDeg, p.theta2_rad / kDeg, p.theta3_rad / kDeg,
                          p.theta0_rad / kDeg, p.x_mm, v.x_dot_mm_s, v.x_ddot_mm_s2,
                          v.theta0_dot / kDeg, v.theta0_ddot / kDeg, p.transmission_rad / kDeg,
                          p.p2_mm.x(), p.p2_mm.y(), p.p3_mm.x(), p.p3_mm.y(),
                          p.p4_mm.x(), p.p4_mm.y(), p.p5_mm.x(), p.p5_mm.y(),
                          p.p6_mm.x(), p.p6_mm.y(), p.rocker_rad / kDeg,
                          statics.rib_moment_Nmm, statics.crank_torque_Nmm,
                          statics.slider_force_N};
    std::vector<double> values(std::begin(row), std::end(row) - (slider_drive ? 0 : 1));
    if (scene.rope.present) {
      // all sliders move together: dL/dt = (sum_k dL/dr_k) r_dot with r_s = p1_radius - p3.x
      const RopeState rope = RopeStateAt(scene, animation, t);
      values.push_back(rope.loop_length_mm);
      values.push_back(rope.speed_ratio * -v.v_p3.x());
    }
    if (scene.ring.present) {
      const RingSample& r = ring.samples[static_cast<std::size_t>(i)];
      double spread = 0;
      values.insert(values.end(), r.rib_deg.begin(), r.rib_deg.end());
      for (std::size_t k = 0; k < r.slider_mm.size(); ++k) {
        values.push_back(r.slider_mm[k]);
        values.push_back(r.slider_mm_s[k]);
      }
      for (double lag : r.out_of_step_deg) spread = std::max(spread, std::abs(lag));
      values.push_back(spread);
    }
    for (std::size_t c = 0; c < values.size(); ++c) {
      // the constructor proved the drive closes with finite rates; a NaN here would be a bug
      if (!solution.ok() || !std::isfinite(values[c])) {
        throw InputError(scene.drive.loc, "no finite solution at t = " + Fixed(t, 3) + " s: " + solution.detail);
      }
      csv += (c == 0 ? "" : ",") + Fixed(values[c], 6);
    }
    csv += "\n";
  }
  return WriteCsv(parsed, csv);
}

namespace {

Series MakeSeries(const std::string& label, std::vector<double> x, std::vector<double> y) {
  Series series;
  series.label = label;
  series.x = std::move(x);
  series.y = std::move(y);
  return series;
}

PlotSpec MakePlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                  std::vector<Series> series) {
  PlotSpec spec;
  spec.title = title;
  spec.x.label = x_label;
  spec.y.label = y_label;
  spec.series = std::move(series);
  return spec;
}

// angle, rope tension and energy against time for every rib (at most eight drawn, so a 48-rib
// antenna's plot stays readable: its ribs move alike unless their ropes differ)
std::vector<std::pair<std::string, PlotSpec>> ReleasePlots(const ReleaseResult& release) {
  const std::size_t ribs = std::min<std::size_t>(release.samples.front().ribs.size(), 8);
  std::vector<double> t;
  std::vector<std::vector<double>> angle(ribs), tension(ribs), energy(ribs);
  for (const ReleaseSample& sample : release.samples) {
    t.push_back(sample.t_s);
    for (std::size_t i = 0; i < ribs; ++i) {
      angle[i].push_back(sample.ribs[i].angle_deg);
      tension[i].push_back(sample.ribs[i].rope_N);
      energy[i].push_back(sample.ribs[i].energy_Nmm);
    }
  }
  std::vector<Series> a, b, c;
  for (std::size_t i = 0; i < ribs; ++i) {
    const std::string label = "rib " + std::to_string(i);
    a.push_back(MakeSeries(label, t, angle[i]));
    b.push_back(MakeSeries(label, t, tension[i]));
    c.push_back(MakeSeries(label, t, energy[i]));
  }
  // the first second, where ropes of different lengths take up the rib at different instants
  PlotSpec start = MakePlot("Rope tension as the ropes take up the ribs", "t (s)", "tension (N)", b);
  start.x.min = 0.0;
  start.x.max = std::min(1.0, t.back());
  for (Series& series : start.series) {
    std::size_t n = 0;
    while (n < series.x.size() && series.x[n] <= *start.x.max + 1e-12) ++n;
    series.x.resize(n);
    series.y.resize(n);
  }
  return {{"release_angle", MakePlot("Rib angle during release", "t (s)", "elevation (°)", a)},
          {"release_tension", MakePlot("Rope tension during release", "t (s)", "tension (N)", b)},
          {"release_tension_start", start},
          {"release_energy", MakePlot("Energy of each rib (kinetic + spring + gravity)", "t (s)",
                                      "energy (N·mm)", c)}};
}

// the six-bar's plots: Fig. 3.3, the MATLAB listing's, Fig. 3.12, and the rope's and ring's
std::vector<std::pair<std::string, PlotSpec>> SixBarPlots(const SceneDesc& scene, const AntennaAnimation& animation) {
  const std::vector<double> times = SceneSampleTimes(scene, animation);

  // the columns the plots draw, sampled as `solve` samples them
  const RibLoad load = RibLoadOf(scene);
  std::vector<double> t, theta1, theta0, x, x_dot, x_ddot, theta0_dot, theta0_ddot, torque, rope_speed;
  std::vector<std::vector<double>> lengths(6);
  for (double time : times) {
    const SixBarSolution m = animation.MotionAt(time);
    const SixBarPose& p = m.pose;
    t.push_back(time);
    theta1.push_back(p.theta1_rad / kDeg);
    theta0.push_back(p.theta0_rad / kDeg);
    x.push_back(p.x_mm);
    x_dot.push_back(m.rates.x_dot_mm_s);
    x_ddot.push_back(m.rates.x_ddot_mm_s2);
    theta0_dot.push_back(m.rates.theta0_dot / kDeg);
    theta0_ddot.push_back(m.rates.theta0_ddot / kDeg);
    torque.push_back(SolveStatics(animation.geometry(), p.theta1_rad, load).crank_torque_Nmm);
    // the MATLAB's d1..d6: every link's length from its joints, a check that they hold
    const Eigen::Vector2d* ends[6][2] = {{&p.p1_mm, &p.p4_mm}, {&p.p4_mm, &p.p5_mm}, {&p.p5_mm, &p.p6_mm},
                                         {&p.p1_mm, &p.p6_mm}, {&p.p1_mm, &p.p2_mm}, {&p.p2_mm, &p.p3_mm}};
    for (int k = 0; k < 6; ++k) lengths[static_cast<std::size_t>(k)].push_back((*ends[k][1] - *ends[k][0]).norm());
    if (scene.rope.present) {
      rope_speed.push_back(RopeStateAt(scene, animation, time).speed_ratio * -m.rates.v_p3.x());
    }
  }
  std::vector<std::pair<std::string, PlotSpec>> plots;
  plots.push_back({"fig3_3_displacement",
                   MakePlot("Displacement relationship (thesis Fig. 3.3)", "θ₀ (°)", "x (mm)",
                            {MakeSeries("x against θ₀", theta0, x)})});
  plots.push_back({"velocity", MakePlot("Slider and output velocities (App. A.3)", "ẋ (mm/s)",
                                        "dθ₀/dt (°/s)", {MakeSeries("dθ₀/dt against ẋ", x_dot, theta0_dot)})});
  const char* names[6] = {"L1 = |p1 p4|", "L4 = |p4 p5|", "L5 = |p5 p6|",
                          "L6 = |p1 p6|", "L0 = |p1 p2|", "L2 = |p2 p3|"};
  std::vector<Series> length_series;
  for (int k = 0; k < 6; ++k) length_series.push_back(MakeSeries(names[k], theta1, lengths[static_cast<std::size_t>(k)]));
  plots.push_back({"link_lengths", MakePlot("Link lengths over the drive (App. A.3)", "θ₁ (°)", "length (mm)",
                                            std::move(length_series))});
  plots.push_back({"x_acceleration", MakePlot("Slider acceleration", "t (s)", "ẍ (mm/s²)",
                                              {MakeSeries("ẍ", t, x_ddot)})});
  plots.push_back({"theta0_acceleration", MakePlot("Output angular acceleration", "t (s)", "d²θ₀/dt² (°/s²)",
                                                   {MakeSeries("d²θ₀/dt²", t, theta0_ddot)})});
  plots.push_back({"fig3_12_torque",
                   MakePlot("Crank torque that holds one rib (thesis Fig. 3.12)", "θ₁ (°)", "torque at p1, counter-clockwise + (N·mm)",
                            {MakeSeries(load.gravity ? "gravity on, no counterweight" : "zero g", theta1, torque)})});
  if (scene.rope.present) {
    plots.push_back({"rope_speed", MakePlot("Rope speed at the drum", "t (s)", "dL/dt (mm/s)",
                                            {MakeSeries("loop length rate", t, rope_speed)})});
  }
  if (scene.ring.present) {
    const RingRun ring = SolveRing(scene, animation, times);
    std::vector<double> slider, slider_rate;
    for (const RingSample& sample : ring.samples) {
      slider.push_back(sample.slider_mm.front());
      slider_rate.push_back(sample.slider_mm_s.front());
    }
    plots.push_back({"fig4_5_slider_position",
                     MakePlot("Seven-bar slider position (thesis Fig. 4.5)", "t (s)", "leg length (mm)",
                              {MakeSeries("loop 0", t, slider)})});
    plots.push_back({"fig4_6_slider_velocity",
                     MakePlot("Seven-bar slider velocity (thesis Fig. 4.6)", "t (s)", "slider rate (mm/s)",
                              {MakeSeries("loop 0", t, slider_rate)})});
  }
  return plots;
}

// --- the thesis's mechanism diagrams (Figs 3.1, 3.2, A.1, A.2), drawn from the solved geometry

// the direction (rad) halfway across the widest gap between the lines that meet at a joint, rounded
// to 45 degrees when that stays in the gap: where its ground symbol crosses none of them
double FreeDirection(std::vector<double> directions_rad) {
  const double kTurn = 2 * 3.14159265358979323846;
  for (double& d : directions_rad) d = std::fmod(std::fmod(d, kTurn) + kTurn, kTurn);
  std::sort(directions_rad.begin(), directions_rad.end());
  double best_from = 0, best_gap = -1;
  for (std::size_t i = 0; i < directions_rad.size(); ++i) {
    const double from = directions_rad[i];
    const double to = i + 1 < directions_rad.size() ? directions_rad[i + 1] : directions_rad[0] + kTurn;
    if (to - from > best_gap) best_gap = to - from, best_from = from;
  }
  const double mid = best_from + best_gap / 2;
  const double rounded = std::round(mid / (kTurn / 8)) * (kTurn / 8);
  return std::abs(rounded - mid) < best_gap / 2 - 0.7 ? rounded : mid;
}

double DirectionOf(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

// Figs 3.1 and 3.2: the six-bar at `pose` in the thesis frame (p1 at the origin, slider on +x, mm);
// the slider's guide spans the slider's travel over the drive. With `dimensioned`, every link length
// and C1, C2, C4 as dimension lines with their values and the angles with theirs (Fig. 3.2); without,
// the links and lengths named by their symbols only (Fig. 3.1).
DiagramSpec SixBarDiagram(const SixBarGeometry& g, const SixBarPose& pose, double p3x_min_mm,
                          double p3x_max_mm, bool dimensioned) {
  using Eigen::Vector2d;
  const SixBarPose& p = pose;
  const double block_length = 30, block_height = 16;
  DiagramSpec spec;
  spec.title = dimensioned ? "Link lengths and angles of the six-bar (thesis Fig. 3.2)"
                           : "Configuration of the six-bar deployment mechanism (thesis Fig. 3.1)";
  spec.width_px = 960;
  spec.height_px = 900;
  spec.margin_px = 48;
  auto mm = [](double v) { return FormatShortest(std::round(v * 100) / 100) + " mm"; };
  auto deg = [](double rad) { return Fixed(rad / kDeg, 1) + "°"; };
  auto named = [&](const std::string& symbol, const std::string& value) {
    return dimensioned ? symbol + " = " + value : symbol;
  };

  // the bell crank is one rigid link: its two arms on a plate
  spec.plates.push_back({{p.p1_mm, p.p2_mm, p.p4_mm}});
  // construction: the ground link p1 p6, p6's foot p7 and the reference ray of theta0
  const double theta0_ref = g.gamma_rad - 3.14159265358979323846;  // theta0 = rocker + pi - gamma
  spec.lines.push_back({p.p1_mm, p.p6_mm, DiagramStroke::kDashed, ""});
  spec.lines.push_back({p.p7_mm, p.p6_mm, DiagramStroke::kDashed, ""});
  spec.lines.push_back({p.p6_mm, p.p6_mm + 55 * Vector2d(std::cos(theta0_ref), std::sin(theta0_ref)),
                        DiagramStroke::kDashed, ""});
  // the links, named on the configuration diagram (the dimensioned one names them on its dimensions)
  auto link = [&](const Vector2d& a, const Vector2d& b, const std::string& symbol) {
    spec.lines.push_back({a, b, DiagramStroke::kLink, dimensioned ? "" : symbol});
  };
  link(p.p1_mm, p.p2_mm, "L₀");
  link(p.p1_mm, p.p4_mm, "L₁");
  link(p.p2_mm, p.p3_mm, "L₂");
  link(p.p4_mm, p.p5_mm, "L₄");
  link(p.p6_mm, p.p5_mm, "L₅");
  // the slider on its guide, the guide's top along the slider line's underside
  DiagramSlider slider;
  slider.p_mm = p.p3_mm;
  slider.length_mm = block_length;
  slider.height_mm = block_height;
  slider.guide_a_mm = Vector2d(p3x_min_mm - block_length, -block_height / 2);
  slider.guide_b_mm = Vector2d(std::max(p3x_max_mm, p.p7_mm.x()) + block_length, -block_height / 2);
  spec.sliders.push_back(slider);

  // joints; p1 and p6 are fixed to the hub
  const double ground_p1 = FreeDirection({p.theta1_rad, p.theta1_rad + g.gamma_rad, g.phi_rad(), 0.0});
  const double ground_p6 = FreeDirection({p.rocker_rad, DirectionOf(p.p6_mm, p.p1_mm), -1.5707963267948966, theta0_ref});
  spec.joints.push_back({p.p1_mm, "p₁", true, ground_p1});
  spec.joints.push_back({p.p2_mm, "p₂", false, 0});
  spec.joints.push_back({p.p3_mm, "p₃", false, 0});
  spec.joints.push_back({p.p4_mm, "p₄", false, 0});
  spec.joints.push_back({p.p5_mm, "p₅", false, 0});
  spec.joints.push_back({p.p6_mm, "p₆", true, ground_p6});
  spec.joints.push_back({p.p7_mm, "p₇", false, 0});

  // angles: theta1 from the slider line, gamma between the arms, theta3 from the ground line,
  // theta2 at the slider, theta0 at the rib hinge from its reference ray (App. A.3's definition)
  spec.angles.push_back({p.p1_mm, 0, p.theta1_rad, 24, named("θ₁", deg(p.theta1_rad))});
  spec.angles.push_back({p.p1_mm, p.theta1_rad, p.theta1_rad + g.gamma_rad, 40, named("γ", deg(g.gamma_rad))});
  spec.angles.push_back({p.p1_mm, g.phi_rad(), g.phi_rad() + p.theta3_rad, 72, named("θ₃", deg(p.theta3_rad))});
  if (!dimensioned) {
    spec.angles.push_back({p.p3_mm, 3.14159265358979323846 - p.theta2_rad, 3.14159265358979323846, 30, "θ₂"});
  }
  spec.angles.push_back({p.p6_mm, theta0_ref, theta0_ref + p.theta0_rad, 28, named("θ₀", deg(p.theta0_rad))});

  // lengths: along the slider line C2 then C1 (p1 to p7), C4 up to p6, x from p7 back to p3
  const Vector2d c2_end(g.C2_mm, 0);
  const double below = -block_height / 2 - 26;
  spec.dimensions.push_back({p.p1_mm, c2_end, below, named("C₂", mm(g.C2_mm))});
  spec.dimensions.push_back({c2_end, p.p7_mm, below, named("C₁", mm(g.C1_mm))});
  spec.dimensions.push_back({p.p7_mm, p.p6_mm, -(block_length / 2 + 22), named("C₄", mm(g.C4_mm))});
  if (!dimensioned) {
    spec.dimensions.push_back({p.p7_mm, p.p3_mm, below - 24, "x"});
  } else {
    // each link's dimension outside the linkage: L0 below its arm, clear of theta1's arc, L2 above
    // the rod (the slider is below it), the long links on their outer sides
    spec.dimensions.push_back({p.p1_mm, p.p2_mm, -22, "L₀ = " + mm(g.L0_mm)});
    spec.dimensions.push_back({p.p1_mm, p.p4_mm, 16, "L₁ = " + mm(g.L1_mm)});
    spec.dimensions.push_back({p.p2_mm, p.p3_mm, 16, "L₂ = " + mm(g.L2_mm)});
    spec.dimensions.push_back({p.p4_mm, p.p5_mm, 16, "L₄ = " + mm(g.L4_mm)});
    spec.dimensions.push_back({p.p6_mm, p.p5_mm, -16, "L₅ = " + mm(g.L5_mm)});
    spec.dimensions.push_back({p.p7_mm, p.p3_mm, below - 24, "x = " + mm(p.x_mm)});
  }
  return spec;
}

// the rope's wrap on each pulley as arcs, counter-clockwise from the smaller angle (world xy, mm)
void AddRope(const RopeState& rope, DiagramSpec* spec) {
  const std::size_t n = rope.pulleys.size();
  for (const RopeSpan& span : rope.spans) {
    spec->lines.push_back({span.p_W_leave_mm, span.p_W_arrive_mm, DiagramStroke::kRope, ""});
  }
  for (std::size_t j = 0; j < n; ++j) {
    const RopePulley& pulley = rope.pulleys[j];
    const RopeSpan& in = rope.spans[(j + n - 1) % n];
    const RopeSpan& out = rope.spans[j];
    double a_in = DirectionOf(pulley.p_WC_mm, in.p_W_arrive_mm);
    double a_out = DirectionOf(pulley.p_WC_mm, out.p_W_leave_mm);
    if (pulley.sense == WrapSense::kClockwise) std::swap(a_in, a_out);
    while (a_out < a_in) a_out += 2 * 3.14159265358979323846;
    spec->arcs.push_back({pulley.p_WC_mm, pulley.radius_mm, a_in, a_out, DiagramStroke::kRope});
  }
}

std::string PulleyLabel(const RopePulley& pulley) {
  static const char* const kSub[10] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string digits;
  for (char c : std::to_string(pulley.index)) digits += kSub[c - '0'];
  if (pulley.kind == PulleyKind::kSlider) return "S" + digits;
  return pulley.kind == PulleyKind::kDrum ? "F" + digits + " (drum)" : "F" + digits;
}

// Fig. A.1: the whole rope loop seen from +z at `rope`'s state (world xy, mm), the ribs' radial
// lines dashed.
DiagramSpec RopeLoopDiagram(const RopeLayout& layout, const RopeState& rope, double r_s_mm) {
  DiagramSpec spec;
  spec.title = "Rope and pulley base seen from above, r_s = " + Fixed(r_s_mm, 1) + " mm (thesis Fig. A.1)";
  spec.width_px = 900;
  spec.height_px = 900;
  const double reach = layout.fixed_radius_mm + layout.fixed_pulley_radius_mm + 12;
  for (int k = 0; k < layout.ribs; ++k) {
    const double a = layout.azimuth0_rad + 2 * 3.14159265358979323846 * k / layout.ribs;
    spec.lines.push_back({Eigen::Vector2d::Zero(), reach * Eigen::Vector2d(std::cos(a), std::sin(a)),
                          DiagramStroke::kDashed, ""});
  }
  spec.circles.push_back({Eigen::Vector2d::Zero(), layout.fixed_radius_mm, DiagramStroke::kDashed, "", false});
  for (const RopePulley& pulley : rope.pulleys) {
    spec.circles.push_back({pulley.p_WC_mm, pulley.radius_mm, DiagramStroke::kThin, PulleyLabel(pulley), true});
  }
  AddRope(rope, &spec);
  spec.joints.push_back({Eigen::Vector2d::Zero(), "O", false, 0});
  return spec;
}

// Fig. A.2: one span, slider pulley S0 to fixed pulley F0, with the lengths and angles of App. A.2
// as docs/rope-pulley.md corrects them: R1 the slider pulley's distance from the axis, R2 the fixed
// pulley's, theta1 between them, L the centre distance, D the free span, r1 and r2 the radii,
// alpha half the slider pulley's wrap.
DiagramSpec RopeSpanDiagram(const RopeState& rope) {
  using Eigen::Vector2d;
  const RopePulley& s = rope.pulleys[0];
  const RopePulley& f = rope.pulleys[1];
  const RopeSpan& span = rope.spans[0];
  DiagramSpec spec;
  spec.title = "Angles and lengths between two pulleys (thesis Fig. A.2)";
  spec.width_px = 960;
  spec.height_px = 640;
  spec.circles.push_back({s.p_WC_mm, s.radius_mm, DiagramStroke::kThin, "", true});
  spec.circles.push_back({f.p_WC_mm, f.radius_mm, DiagramStroke::kThin, "", true});
  const Vector2d o = Vector2d::Zero();
  spec.lines.push_back({o, s.p_WC_mm, DiagramStroke::kDashed, "R₁"});
  spec.lines.push_back({o, f.p_WC_mm, DiagramStroke::kDashed, "R₂"});
  spec.lines.push_back({s.p_WC_mm, f.p_WC_mm, DiagramStroke::kDashed, "L"});
  spec.lines.push_back({span.p_W_leave_mm, span.p_W_arrive_mm, DiagramStroke::kRope, "D"});
  spec.lines.push_back({s.p_WC_mm, span.p_W_leave_mm, DiagramStroke::kThin, "r₂"});
  spec.lines.push_back({f.p_WC_mm, span.p_W_arrive_mm, DiagramStroke::kThin, "r₁"});
  // the rope's wrap on both pulleys
  DiagramSpec loop;
  AddRope(rope, &loop);
  spec.arcs.push_back(loop.arcs[0]);
  spec.arcs.push_back(loop.arcs[1]);
  spec.joints.push_back({o, "O", false, 0});
  const double a_s = DirectionOf(o, s.p_WC_mm), a_f = DirectionOf(o, f.p_WC_mm);
  spec.angles.push_back({o, std::min(a_s, a_f), std::max(a_s, a_f), 60, "θ₁"});
  // alpha: from the slider pulley's inward radial line to its tangent point on this span
  const double inward = DirectionOf(s.p_WC_mm, o);
  double tangent = DirectionOf(s.p_WC_mm, span.p_W_leave_mm);
  while (tangent < inward) tangent += 2 * 3.14159265358979323846;
  if (tangent - inward > 3.14159265358979323846) tangent -= 2 * 3.14159265358979323846;
  spec.angles.push_back({s.p_WC_mm, std::min(inward, tangent), std::max(inward, tangent), s.radius_mm * 2.2, "α"});
  spec.texts.push_back({s.p_WC_mm + Vector2d(0, -s.radius_mm * 1.6), "S₀"});
  spec.texts.push_back({f.p_WC_mm + Vector2d(f.radius_mm * 1.3, f.radius_mm * 0.6), PulleyLabel(f)});
  return spec;
}

// the diagrams of a six-bar scene, drawn at the drive's midpoint (where every angle is open)
std::vector<std::pair<std::string, DiagramSpec>> SixBarDiagrams(const SceneDesc& scene,
                                                                const AntennaAnimation& animation) {
  const SixBarPose start = animation.PoseAt(animation.TimeAt(0)), end = animation.PoseAt(animation.TimeAt(1));
  const SixBarPose mid = animation.PoseAt(animation.TimeAt(0.5));
  const double p3x_min = std::min({start.p3_mm.x(), end.p3_mm.x(), mid.p3_mm.x()});
  const double p3x_max = std::max({start.p3_mm.x(), end.p3_mm.x(), mid.p3_mm.x()});
  std::vector<std::pair<std::string, DiagramSpec>> diagrams;
  diagrams.push_back({"fig3_1_configuration", SixBarDiagram(animation.geometry(), mid, p3x_min, p3x_max, false)});
  diagrams.push_back({"fig3_2_dimensions", SixBarDiagram(animation.geometry(), mid, p3x_min, p3x_max, true)});
  if (scene.rope.present) {
    const double t_mid = animation.TimeAt(0.5);
    const RopeState rope = RopeStateAt(scene, animation, t_mid);
    const double r_s = SliderPinRadius(mid, scene.layout.p1_radius_mm.value);
    diagrams.push_back({"figA_1_rope_pulley", RopeLoopDiagram(RopeLayoutOf(scene), rope, r_s)});
    diagrams.push_back({"figA_2_pulley_angles", RopeSpanDiagram(rope)});
  }
  return diagrams;
}

// A scene's plots and diagrams as files, plots/<name>.png|.svg and data/<name>.csv, each with its
// manifest meta; `count` is how many plots and diagrams
std::vector<PlotFile> PlotFiles(const SceneDesc& scene, const AntennaAnimation& animation, std::size_t* count) {
  std::vector<std::pair<std::string, PlotSpec>> plots;
  std::vector<std::pair<std::string, DiagramSpec>> diagrams;
  if (animation.release()) {
    plots = ReleasePlots(*animation.release());
  } else {
    plots = SixBarPlots(scene, animation);
    diagrams = SixBarDiagrams(scene, animation);
  }
  std::vector<PlotFile> files;
  auto add = [&files](const std::string& name, const char* kind, std::vector<std::uint8_t> png, const std::string& svg,
                      const std::string& csv) {
    const std::string meta = JsonFields({{"kind", JsonString(kind)}, {"name", JsonString(name)}});
    const std::string data = JsonFields({{"kind", JsonString("data")}, {"name", JsonString(name)}});
    files.push_back({"plots/" + name + ".png", std::move(png), meta});
    files.push_back({"plots/" + name + ".svg", std::vector<std::uint8_t>(svg.begin(), svg.end()), meta});
    files.push_back({"data/" + name + ".csv", std::vector<std::uint8_t>(csv.begin(), csv.end()), data});
  };
  for (const auto& [name, spec] : plots) add(name, "plot", RenderPlotPng(spec), RenderPlotSvg(spec), SeriesCsv(spec));
  // the diagrams beside them, their data the labelled points
  for (const auto& [name, spec] : diagrams) {
    add(name, "diagram", RenderDiagramPng(spec), RenderDiagramSvg(spec), DiagramCsv(spec));
  }
  *count = plots.size() + diagrams.size();
  return files;
}

}  // namespace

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
      "rope loop (Fig. A.1) and one span's angles and lengths (Fig. A.2), their points as CSV.\n";
  const ParsedArgs parsed = ParseArgs(args, {{"--out", true, ""}}, "plot");
  if (WantsHelp(parsed, kHelp)) return 0;
  const SceneDesc scene = LoadScene(SceneArgument(parsed, "plot", false));
  const AntennaAnimation animation(scene);
  std::size_t count = 0;
  const std::vector<PlotFile> files = PlotFiles(scene, animation, &count);
  OutputFolder out(parsed.Has("--out") ? parsed.Get("--out") : (fs::path("out") / scene.name.value).string());
  for (const PlotFile& f : files) out.Write(f.path, f.bytes, f.meta);
  out.WriteManifest({{"unfurl", JsonString(UNFURL_VERSION)}, {"scene", JsonString(scene.path)}});
  std::printf("%s: %zu plots (PNG and SVG) with their data (CSV) and manifest.json\n", out.root().c_str(), count);
  return 0;
}

int RunDiff(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl diff A.png B.png [--fail T] [--fail-percent P] [--diff-image D.png]\n"
      "\n"
      "Compares two PNGs channel by channel (RGBA). A pixel fails when a channel differs by more\n"
      "than T (0..1, default 0.0039 = 1/255); the images differ when more than P% of pixels fail\n"
      "(default 0). Exit 0 same within tolerance, 1 different, 2 unreadable or different sizes.\n"
      "--diff-image writes the failing pixels in red over a faded copy of A.\n";
  const ParsedArgs parsed = ParseArgs(
      args, {{"--fail", true, ""}, {"--fail-percent", true, ""}, {"--diff-image", true, ""}}, "diff");
  if (WantsHelp(parsed, kHelp)) return 0;
  if (parsed.positional.size() != 2) {
    throw InputError("'unfurl diff' needs two PNG files, got " +
                     std::to_string(parsed.positional.size()));
  }
  DiffOptions options;
  if (parsed.Has("--fail")) options.fail = ParseDouble("--fail", parsed.Get("--fail"), 0.0, 1.0);
  if (parsed.Has("--fail-percent")) {
    options.fail_percent = ParseDouble("--fail-percent", parsed.Get("--fail-percent"), 0.0, 100.0);
  }
  const std::string& path_a = parsed.positional[0];
  const std::string& path_b = parsed.positional[1];
  const Image a = ReadPng(path_a);
  const Image b = ReadPng(path_b);
  if (a.width != b.width || a.height != b.height) {
    throw InputError(SourceLoc{path_b, 0, 0},
                     "image is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", " +
                         path_a + " is " + std::to_string(a.width) + "x" + std::to_string(a.height));
  }
  const DiffResult result = CompareImages(a, b, options);
  if (parsed.Has("--diff-image")) {
    WriteFileAtomically(parsed.Get("--diff-image"), EncodePng(MakeDiffImage(a, b, options)));
  }
  std::printf("%s: %s\n", result.passed ? "PASS" : "FAIL", result.Summary(options.fail).c_str());
  return result.passed ? 0 : 1;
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
    std::printf("%s: %zu triangles, %zu bytes (body %s)\n", path.c_str(), part.mesh.triangle_count(),
                bytes.size(), part.body.c_str());
  }
  return 0;
}

int RunAssemble(const std::vector<std::string>& args) {
  static const char kHelp[] =
      "usage: unfurl assemble DIR... --out DIR [--video mp4|gif|none]\n"
      "\n"
      "Merges the output folders of one render split across jobs (`unfurl render --shard K/N` or\n"
      "--frames A:B) into one: every file each folder's manifest.json lists, checked against its\n"
      "size and SHA-256, then the manifest and, when every frame is there, the video (the render's\n"
      "own setting unless --video says otherwise). The folders must come from the same scene, size,\n"
      "samples and renderer; a frame missing from all of them, or two different files of one name,\n"
      "is an error.\n";
  const ParsedArgs parsed = ParseArgs(args, {{"--out", true, ""}, {"--video", true, ""}}, "assemble");
  if (WantsHelp(parsed, kHelp)) return 0;
  if (parsed.positional.empty()) throw InputError("'unfurl assemble' needs the render folders to merge");
  if (!parsed.Has("--out")) throw InputError("'unfurl assemble' needs --out DIR");
  const std::string out_dir = parsed.Get("--out");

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
  }
  // one render: the same scene, settings and renderer in every part
  const Manifest& first = parts.front().manifest;
  for (const char* key : {"unfurl", "scene_sha256", "renderer", "size", "msaa", "frames", "fps"}) {
    if (first.Field(key).empty()) {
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
        throw InputError(path + " is in none of the " + std::to_string(parts.size()) +
                         " folders: a shard or range is missing (each view has " + std::to_string(frames) + " frames)");
      }
    }
  }

  OutputFolder out(out_dir);
  for (const Source& s : sources) {
    const fs::path from = fs::path(s.dir) / s.entry.path;
    const std::vector<std::uint8_t> bytes = ReadFileBytes(from.string());
    if (bytes.size() != s.entry.bytes || Sha256Hex(bytes) != s.entry.sha256) {
      throw InputError(SourceLoc{from.string(), 0, 0}, "does not match its manifest's size and SHA-256: damaged, or changed since");
    }
    out.Write(s.entry.path, bytes, s.entry.meta);
  }
  std::vector<std::pair<std::string, std::string>> fields;
  for (const auto& field : first.fields) {
    if (field.first != "selection") fields.push_back(field);
  }
  out.WriteManifest(fields);
  std::printf("%s: %zu files from %zu folders (%zu view%s, %d frames each) and manifest.json\n", out.root().c_str(),
              sources.size(), parts.size(), views.size(), views.size() == 1 ? "" : "s", frames);
  const std::string recorded = JsonStringField("{" + JsonFields(first.fields) + "}", "video");
  const std::string video_name = parsed.Has("--video") ? parsed.Get("--video") : (recorded.empty() ? "mp4" : recorded);
  if (video_name != "none" && frames > 1) {
    const VideoFormat format = ParseVideoFormat("--video", video_name);
    MakeVideos(&out, views, frames, std::atof(first.Field("fps").c_str()), format, fields);
  }
  return 0;
}

}  // namespace unfurl
