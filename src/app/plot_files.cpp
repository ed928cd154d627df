// The scene's plots (Fig. 3.3, App. A.3's, Fig. 3.12, Figs 4.5 and 4.6, the release's) and the
// mechanism diagrams (Figs 3.1, 3.2, 4.1, A.1, A.2), built from the solved motion and drawn to files.
#include "app/plot_files.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "app/scene_sampling.h"
#include "core/count_text.h"
#include "core/error.h"
#include "mechanism/rope_pulley.h"
#include "mechanism/seven_bar_ring.h"
#include "mechanism/six_bar_statics.h"
#include "output/file_writer.h"
#include "plot/nice_ticks.h"

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// `column` names the series in data/<plot>.csv: ASCII, the quantity and its unit as `solve` names
// its columns (theta0_deg, x_dot_mm_s, rope3_N), so that a column says what it holds whatever the
// legend says
Series MakeSeries(const std::string& label, const std::string& column, std::vector<double> x, std::vector<double> y) {
  Series series;
  series.label = label;
  series.column = column;
  series.x = std::move(x);
  series.y = std::move(y);
  return series;
}

// One look for every plot: with `tight_x` the x axis spans the data exactly (a drive from its first
// sample to its last, not to the next round number), else it and the y axis are the data's widened
// to whole ticks. `x_column` is the x axis's CSV column, named as MakeSeries's.
PlotSpec MakePlot(const std::string& title, const std::string& x_label, const std::string& x_column,
                  const std::string& y_label, std::vector<Series> series, bool tight_x = true) {
  PlotSpec spec;
  spec.title = title;
  spec.x.label = x_label;
  spec.x.column = x_column;
  spec.y.label = y_label;
  spec.series = std::move(series);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const Series& s : spec.series) {
    for (double v : s.x) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (tight_x && lo < hi) spec.x.min = lo, spec.x.max = hi;
  return spec;
}

// room above the data for the legend, whose rows would otherwise lie on lines that run the plot's
// whole width: the y axis from `lo` to the data's top plus `share` of its span
void LegendRoomAbove(PlotSpec* spec, double lo, double share) {
  double hi = -HUGE_VAL;
  for (const Series& s : spec->series) {
    for (double v : s.y) hi = std::max(hi, v);
  }
  spec->y.min = lo;
  spec->y.max = hi + share * (hi - lo);
}

// room below the data, so that a line along its least value is not hidden by the x axis: the y
// axis from `share` of the data's span below its least value (its top the data's, widened)
void RoomBelow(PlotSpec* spec, double share) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const Series& s : spec->series) {
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (lo < hi) spec->y.min = lo - share * (hi - lo);
}

// The release's plots against time. Up to eight ribs: every rib. More (the 48-rib antenna): the
// envelope over all ribs (thin grey, its least and greatest value at each instant) with rib 0, the
// rib whose rope pulls hardest and the rib that latches last drawn over it.
std::vector<std::pair<std::string, PlotSpec>> ReleasePlots(const ReleaseResult& release) {
  const std::size_t ribs = release.samples.front().ribs.size();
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
  constexpr std::size_t kEveryRib = 8;
  std::vector<std::size_t> shown;
  std::vector<std::string> roles;  // why a rib is drawn, when not every rib is
  std::string note;
  if (ribs <= kEveryRib) {
    for (std::size_t i = 0; i < ribs; ++i) shown.push_back(i), roles.push_back("");
  } else {
    std::size_t hardest = 0, last = 0;
    double last_latch = -HUGE_VAL;
    for (std::size_t i = 0; i < ribs && i < release.peak_rope_N.size(); ++i) {
      if (release.peak_rope_N[i] > release.peak_rope_N[hardest]) hardest = i;
    }
    for (const ReleaseEvent& e : release.events) {
      if (e.kind == ReleaseEventKind::kLatch && e.t_s > last_latch) last_latch = e.t_s, last = static_cast<std::size_t>(e.rib);
    }
    shown = {0};
    roles = {""};
    for (std::size_t i : {hardest, last}) {
      const std::string role = i == hardest ? (i == last ? "pulls hardest, latches last" : "pulls hardest") : "latches last";
      if (i == 0) {
        roles[0] = " (" + role + ")";
      } else if (std::find(shown.begin(), shown.end(), i) == shown.end()) {
        shown.push_back(i);
        roles.push_back(" (" + role + ")");
      }
    }
    note = " (" + CountText(ribs, "rib") + ")";
  }
  // `quantity` and `unit` name the CSV columns as `solve` does: rib3_deg, rope3_N, energy3_Nmm
  auto series_of = [&](const std::vector<std::vector<double>>& columns, const std::string& quantity,
                       const std::string& unit) {
    std::vector<Series> out;
    if (ribs > kEveryRib) {
      std::vector<double> lo(t.size(), HUGE_VAL), hi(t.size(), -HUGE_VAL);
      for (const std::vector<double>& column : columns) {
        for (std::size_t k = 0; k < t.size(); ++k) lo[k] = std::min(lo[k], column[k]), hi[k] = std::max(hi[k], column[k]);
      }
      for (int end = 0; end < 2; ++end) {
        Series s = MakeSeries((end == 0 ? "least of all " : "greatest of all ") + CountText(ribs, "rib"),
                              quantity + (end == 0 ? "_min_" : "_max_") + unit, t, end == 0 ? lo : hi);
        s.colour = Rgb{0.62, 0.62, 0.62};
        s.line_width_px = 1.2;
        s.dashed = end == 0;
        out.push_back(std::move(s));
      }
    }
    for (std::size_t n = 0; n < shown.size(); ++n) {
      Series s = MakeSeries("rib " + std::to_string(shown[n]) + roles[n],
                            quantity + std::to_string(shown[n]) + "_" + unit, t, columns[shown[n]]);
      s.colour_index = static_cast<int>(n);
      out.push_back(std::move(s));
    }
    return out;
  };
  // the first second, where ropes of different lengths take up the rib at different instants
  PlotSpec start = MakePlot("Rope tension as the ropes take up the ribs" + note, "t (s)", "t_s", "rope tension T (N)",
                            series_of(tension, "rope", "N"));
  start.x.min = 0.0;
  start.x.max = std::min(1.0, t.back());
  for (Series& series : start.series) {
    std::size_t n = 0;
    while (n < series.x.size() && series.x[n] <= *start.x.max + 1e-12) ++n;
    series.x.resize(n);
    series.y.resize(n);
  }
  PlotSpec angle_plot = MakePlot("Rib angle during the torsion-spring release" + note, "t (s)", "t_s",
                                 "rib elevation (°)", series_of(angle, "rib", "deg"));
  PlotSpec tension_plot = MakePlot("Rope tension during the release" + note, "t (s)", "t_s", "rope tension T (N)",
                                   series_of(tension, "rope", "N"));
  // a latched rib (0 deg) and a slack rope (0 N) stay in sight above the axis
  for (PlotSpec* spec : {&angle_plot, &tension_plot, &start}) RoomBelow(spec, 0.04);
  return {{"release_angle", std::move(angle_plot)},
          {"release_tension", std::move(tension_plot)},
          {"release_tension_start", start},
          {"release_energy", MakePlot("Energy of each rib: kinetic + spring + gravity" + note, "t (s)", "t_s",
                                      "energy (N·mm)", series_of(energy, "energy", "Nmm"))}};
}

// the six-bar's plots: Fig. 3.3, the MATLAB listing's (App. A.3), Fig. 3.12, and the rope's and
// ring's, against the drive as `solve` samples it
std::vector<std::pair<std::string, PlotSpec>> SixBarPlots(const SceneDesc& scene, const AntennaAnimation& animation) {
  const std::vector<double> times = SceneSampleTimes(scene, animation);
  // the rates at the move's first and last instants are the move's own (its limits from inside),
  // not the holds' zero: a constant-rate drive starts and stops at once, and a line dropped to zero
  // within one sample is no motion the mechanism makes
  const DriveMotion& drive_motion = animation.drive();
  const double inset_s = 1e-9 * (drive_motion.t_end_s - drive_motion.t_start_s);
  std::vector<double> rate_times;
  for (double time : times) {
    if (std::abs(time - drive_motion.t_start_s) <= inset_s) time = drive_motion.t_start_s + inset_s;
    if (std::abs(time - drive_motion.t_end_s) <= inset_s) time = drive_motion.t_end_s - inset_s;
    rate_times.push_back(time);
  }

  // the columns the plots draw, sampled as `solve` samples them
  const RibLoad load = RibLoadOf(scene);
  std::vector<double> t, theta1, theta0, x, x_dot, x_ddot, theta0_dot, theta0_ddot, torque, rope_speed;
  std::vector<std::vector<double>> lengths(6);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double time = times[i];
    const SixBarSolution m = animation.MotionAt(rate_times[i]);
    const SixBarSolution at = animation.MotionAt(time);
    const SixBarPose& p = at.pose;
    t.push_back(time);
    theta1.push_back(p.theta1_rad / kDeg);
    theta0.push_back(p.theta0_rad / kDeg);
    x.push_back(p.x_mm);
    x_dot.push_back(m.rates.x_dot_mm_s);
    x_ddot.push_back(m.rates.x_ddot_mm_s2);
    theta0_dot.push_back(m.rates.theta0_dot / kDeg);
    theta0_ddot.push_back(m.rates.theta0_ddot / kDeg);
    torque.push_back(SolveStatics(animation.geometry(), p.theta1_rad, load).crank_torque_Nmm);
    // the MATLAB's d1..d6, longest first as they lie on the plot: every link's length from its
    // joints, a check that they hold
    const Eigen::Vector2d* ends[6][2] = {{&p.p1_mm, &p.p6_mm}, {&p.p4_mm, &p.p5_mm}, {&p.p1_mm, &p.p4_mm},
                                         {&p.p5_mm, &p.p6_mm}, {&p.p2_mm, &p.p3_mm}, {&p.p1_mm, &p.p2_mm}};
    for (int k = 0; k < 6; ++k) lengths[static_cast<std::size_t>(k)].push_back((*ends[k][1] - *ends[k][0]).norm());
    if (scene.rope.present) {
      rope_speed.push_back(RopeStateAt(scene, animation, time).speed_ratio * -m.rates.v_p3.x());
    }
  }
  // a lone series is named by the drive it follows
  const std::string drive = "θ₁ from " + Fixed(theta1.front(), 0) + "° to " + Fixed(theta1.back(), 0) + "° in " +
                            Fixed(t.back() - t.front(), 0) + " s";
  std::vector<std::pair<std::string, PlotSpec>> plots;
  plots.push_back({"fig3_3_displacement",
                   MakePlot("Displacement relationship: output angle against slider position (thesis Fig. 3.3)",
                            "x (mm)", "x_mm", "θ₀ (°)", {MakeSeries(drive, "theta0_deg", x, theta0)})});
  plots.push_back({"a3_velocity", MakePlot("Velocity relationship: output against slider velocity (App. A.3)",
                                           "ẋ (mm/s)", "x_dot_mm_s", "dθ₀/dt (°/s)",
                                           {MakeSeries(drive, "theta0_dot_deg_s", x_dot, theta0_dot)}, false)});
  const char* names[6] = {"L₆ = |p₁p₆|", "L₄ = |p₄p₅|", "L₁ = |p₁p₄|", "L₅ = |p₅p₆|", "L₂ = |p₂p₃|", "L₀ = |p₁p₂|"};
  const char* columns[6] = {"L6_mm", "L4_mm", "L1_mm", "L5_mm", "L2_mm", "L0_mm"};
  std::vector<Series> length_series;
  for (int k = 0; k < 6; ++k) {
    length_series.push_back(MakeSeries(names[k], columns[k], theta1, lengths[static_cast<std::size_t>(k)]));
  }
  PlotSpec link_lengths = MakePlot("Link lengths over the drive, from the joints' positions (App. A.3)", "θ₁ (°)",
                                   "theta1_deg", "link length (mm)", std::move(length_series));
  LegendRoomAbove(&link_lengths, 0.0, 0.45);
  plots.push_back({"a3_link_lengths", std::move(link_lengths)});
  plots.push_back({"a3_acceleration", MakePlot("Acceleration relationship: output against slider acceleration (App. A.3)",
                                               "ẍ (mm/s²)", "x_ddot_mm_s2", "d²θ₀/dt² (°/s²)",
                                               {MakeSeries(drive, "theta0_ddot_deg_s2", x_ddot, theta0_ddot)}, false)});
  plots.push_back({"a3_x_acceleration", MakePlot("Slider acceleration over the drive (App. A.3)", "t (s)", "t_s",
                                                 "ẍ (mm/s²)", {MakeSeries(drive, "x_ddot_mm_s2", t, x_ddot)})});
  plots.push_back({"a3_theta0_acceleration",
                   MakePlot("Output angular acceleration over the drive (App. A.3)", "t (s)", "t_s", "d²θ₀/dt² (°/s²)",
                            {MakeSeries(drive, "theta0_ddot_deg_s2", t, theta0_ddot)})});
  plots.push_back({"fig3_12_torque",
                   MakePlot("Torque at the crank p₁ that holds one rib (thesis Fig. 3.12)", "θ₁ (°)", "theta1_deg",
                            "τ at p₁, counter-clockwise positive (N·mm)",
                            {MakeSeries(load.gravity ? "rib under gravity, no counterweight" : "zero g",
                                        "crank_torque_Nmm", theta1, torque)})});
  if (scene.rope.present) {
    plots.push_back({"rope_speed", MakePlot("Rate of the rope loop's length at the drum (App. A.2)", "t (s)", "t_s",
                                            "dL/dt (mm/s)",
                                            {MakeSeries("loop length L; negative: the drum winds rope in",
                                                        "rope_speed_mm_s", t, rope_speed)})});
  }
  if (scene.ring.present) {
    const RingRun ring = SolveRing(scene, animation, rate_times);
    std::vector<double> slider, slider_rate;
    for (std::size_t i = 0; i < ring.samples.size(); ++i) {
      slider.push_back(ring.samples[i].slider_mm.front());
      slider_rate.push_back(ring.samples[i].slider_mm_s.front());
    }
    // a nominal ring's loops all move alike; a perturbed one's differ, and loop 0 is one of them
    const std::string loops = scene.ring.perturbations.empty()
                                  ? "loop 0 (all " + CountText(animation.ring()->ribs, "loop") + " alike)"
                                  : "loop 0";
    plots.push_back({"fig4_5_slider_position",
                     MakePlot("Position of the seven-bar's slider against time (thesis Fig. 4.5)", "t (s)", "t_s",
                              "slider position s = |AB| (mm)", {MakeSeries(loops, "ring_slider0_mm", t, slider)})});
    plots.push_back({"fig4_6_slider_velocity",
                     MakePlot("Velocity of the seven-bar's slider against time (thesis Fig. 4.6)", "t (s)", "t_s",
                              "slider velocity ds/dt (mm/s)", {MakeSeries(loops, "ring_slider0_mm_s", t, slider_rate)})});
  }
  return plots;
}

// --- the thesis's mechanism diagrams (Figs 3.1, 3.2, 4.1, A.1, A.2), drawn from the solved geometry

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
  // theta0 is App. A.3's (the MATLAB's 2 pi - ((gamma - phi) + (alpha + beta))): counter-clockwise
  // from this ray to the rocker, 213 to 289 degrees, so the ray is named where theta0 is zero
  const Vector2d theta0_ray(std::cos(theta0_ref), std::sin(theta0_ref));
  spec.lines.push_back({p.p6_mm, p.p6_mm + 55 * theta0_ray, DiagramStroke::kDashed, ""});
  spec.texts.push_back({p.p6_mm + 66 * theta0_ray, "θ₀ = 0"});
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
  // p1's ground symbol also keeps off the extension lines of the dimensions that start at p1: C2's
  // straight down, and on the dimensioned drawing L1's left of its arm and L0's right of its arm
  std::vector<double> at_p1 = {p.theta1_rad, p.theta1_rad + g.gamma_rad, g.phi_rad(), 0.0, -kPi / 2};
  if (dimensioned) at_p1.push_back(p.theta1_rad + g.gamma_rad + kPi / 2), at_p1.push_back(p.theta1_rad - kPi / 2);
  const double ground_p1 = FreeDirection(at_p1);
  // p6's ground symbol also keeps out of the sector theta0's arc sweeps (240 degrees and more)
  std::vector<double> at_p6 = {p.rocker_rad, DirectionOf(p.p6_mm, p.p1_mm), -1.5707963267948966, theta0_ref};
  for (int k = 1; k < 16; ++k) at_p6.push_back(theta0_ref + p.theta0_rad * k / 16);
  const double ground_p6 = FreeDirection(at_p6);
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

// Fig. 4.1: the seven-bar spatial loop between ribs 0 and 1 with both ribs at bay angle beta (the
// drive's midpoint), in two views of one drawing, mm: on the left the view along the hub axis
// (from +z, turned so that the plane bisecting the two ribs points up; the hub axis at the origin),
// on the right rib 0's radial plane (r outward, z up, drawn level with the top view's hinges). The
// seven links: hub, rib 0, spider A, guide, rod, spider B, rib 1; six revolutes (the hinges p6, p6',
// u1 and u2 at A, u3 and u4 at B) and the slider P between A and B (docs/seven-bar.md). A
// revolute's axis in a view's plane is a centre line through its circle, at its projected length;
// one seen end-on is the circle alone.
DiagramSpec SevenBarDiagram(const SevenBarParams& params, double beta_rad) {
  using Eigen::Vector2d;
  using Eigen::Vector3d;
  const SevenBarLoopPose loop = SymmetricLoopPose(params, 0, beta_rad);
  const Eigen::Isometry3d X_W_rib0 = RibPose(params, 0, beta_rad), X_W_rib1 = RibPose(params, 1, beta_rad);
  const double half_bay = kPi / params.ribs;
  const double azimuth0 = params.azimuth0_deg * kDeg;
  // the top view: world xy turned by psi, so the bisecting plane is the drawing's +y
  const double psi = kPi / 2 - (azimuth0 + half_bay);
  const Eigen::Matrix2d R_top = Eigen::Rotation2Dd(psi).toRotationMatrix();
  auto top = [&](const Vector3d& p_W) -> Vector2d { return R_top * p_W.head<2>(); };
  auto top_dir = [&](const Vector3d& v_W) -> Vector2d { return R_top * v_W.head<2>(); };
  const double rib_reach = params.mount_distance_mm + 70;  // each rib drawn a little past its mount
  const Vector3d p_W_hinge0 = X_W_rib0.translation(), p_W_hinge1 = X_W_rib1.translation();
  const Vector3d rib0_x = X_W_rib0.linear().col(0), rib1_x = X_W_rib1.linear().col(0);
  const Vector2d h0 = top(p_W_hinge0), h1 = top(p_W_hinge1);
  // the side view: rib 0's radial plane, (r, z), right of the top view, its hinge level with h0
  const Vector3d e_r0(std::cos(azimuth0), std::sin(azimuth0), 0);
  const double top_half_width = (params.hinge_radius_mm + rib_reach * std::cos(beta_rad)) * std::sin(half_bay) + 40;
  const Vector2d side_origin(top_half_width + 130, h0.y() - params.hinge_height_mm);
  auto side = [&](const Vector3d& p_W) -> Vector2d { return side_origin + Vector2d(p_W.dot(e_r0), p_W.z()); };
  auto side_dir = [&](const Vector3d& v_W) -> Vector2d { return Vector2d(v_W.dot(e_r0), v_W.z()); };
  auto mm = [](double v) { return FormatShortest(std::round(v * 100) / 100) + " mm"; };

  DiagramSpec spec;
  spec.title = "Configuration of the seven-bar spatial mechanism between two ribs, β = " +
               Fixed(beta_rad / kDeg, 1) + "° (thesis Fig. 4.1)";
  spec.width_px = 1100;
  spec.height_px = 720;
  spec.margin_px = 44;
  // an axis through a joint: a centre line at its projected length, named at its far end
  auto axis = [&](const Vector2d& p, const Vector2d& direction, const std::string& name, double half = 30) {
    if (direction.norm() < 0.15) return;  // seen end-on: the joint's circle alone
    spec.lines.push_back({p - half * direction, p + half * direction, DiagramStroke::kAxis, ""});
    if (!name.empty()) spec.texts.push_back({p + (half + 8) * direction, name});
  };

  // --- the view along the hub axis: the hub axis O, the hinges on the hub, the ribs in their
  // radial planes 360/N apart
  const Vector2d o(0, 0), a = top(loop.p_WA), b = top(loop.p_WB);
  const Vector2d m0 = top(X_W_rib0 * Vector3d(params.mount_distance_mm, params.mount_height_mm, 0));
  const Vector2d m1 = top(X_W_rib1 * Vector3d(params.mount_distance_mm, params.mount_height_mm, 0));
  spec.circles.push_back({o, 2.5, DiagramStroke::kThin, "O", true});
  const double mid_reach = params.hinge_radius_mm + 0.45 * rib_reach * std::cos(beta_rad);
  spec.angles.push_back({o, std::atan2(h0.y(), h0.x()), std::atan2(h1.y(), h1.x()), mid_reach,
                         "360°/" + std::to_string(params.ribs) + " = " + FormatShortest(360.0 / params.ribs) + "°"});
  spec.lines.push_back({o, h0, DiagramStroke::kDashed, ""});
  spec.lines.push_back({o, h1, DiagramStroke::kDashed, ""});
  spec.dimensions.push_back({o, h0, -16, mm(params.hinge_radius_mm)});
  // the links: the ribs past their mounts, the 90-degree parts out to the U centres, the leg
  spec.lines.push_back({h0, top(p_W_hinge0 + rib_reach * rib0_x), DiagramStroke::kLink, "rib 0"});
  spec.lines.push_back({h1, top(p_W_hinge1 + rib_reach * rib1_x), DiagramStroke::kLink, "rib 1"});
  if ((a - m0).norm() > 1e-6) spec.lines.push_back({m0, a, DiagramStroke::kLink, ""});
  if ((b - m1).norm() > 1e-6) spec.lines.push_back({m1, b, DiagramStroke::kLink, ""});
  // the slider P: the guide from A, the block on it at the leg's middle, the rod from it to B
  const Vector2d d = (b - a).normalized();
  DiagramSlider slider;
  slider.p_mm = (a + b) / 2;
  slider.direction_rad = std::atan2(d.y(), d.x());
  slider.length_mm = 30;
  slider.height_mm = 14;
  slider.guide_a_mm = a;
  slider.guide_b_mm = slider.p_mm + d * (slider.length_mm / 2 + 10);
  slider.label = "P";
  slider.ground = false;
  spec.sliders.push_back(slider);
  spec.lines.push_back({slider.p_mm, b, DiagramStroke::kThin, ""});
  // the joints: the hinges on the hub (ground, toward the axis), A and B, and their axes
  spec.joints.push_back({h0, "p₆", true, std::atan2(-h0.y(), -h0.x()) + 0.35});
  spec.joints.push_back({h1, "p₆′", true, std::atan2(-h1.y(), -h1.x()) - 0.35});
  spec.joints.push_back({a, "A", false, 0});
  spec.joints.push_back({b, "B", false, 0});
  // the hinges' axes short enough not to cross each other between the hinges
  const double hinge_axis = 0.4 * (h1 - h0).norm();
  axis(h0, top_dir(X_W_rib0.linear().col(2)), "", hinge_axis);
  axis(h1, top_dir(X_W_rib1.linear().col(2)), "", hinge_axis);
  axis(a, top_dir(loop.u1_W), "u₁");
  axis(a, top_dir(loop.n_W), "u₂");
  axis(b, top_dir(loop.n_W), "u₃");
  axis(b, top_dir(loop.u4_W), "u₄");
  // the leg's length is the slider's position s; the U centres stand o_m off their ribs' planes
  spec.dimensions.push_back({a, b, -30, "s = |AB| = " + mm(loop.leg_length_mm)});
  if (params.mount_offset_mm > 0) spec.dimensions.push_back({a, m0, -18, "oₘ = " + mm(params.mount_offset_mm)});
  spec.texts.push_back({Vector2d(0, -48), "seen along the hub axis"});

  // --- rib 0's radial plane: the hub axis, the hinge, the rib at beta to its mount A
  const Vector2d s_axis = side(Vector3d(0, 0, params.hinge_height_mm)), s_h = side(p_W_hinge0);
  const Vector2d s_a = side(loop.p_WA);
  const Vector2d s_m = side(X_W_rib0 * Vector3d(params.mount_distance_mm, params.mount_height_mm, 0));
  spec.lines.push_back({s_axis - Vector2d(0, 60), s_axis + Vector2d(0, 90), DiagramStroke::kAxis, ""});
  spec.lines.push_back({s_axis, s_h, DiagramStroke::kDashed, ""});
  spec.lines.push_back({s_h, s_h + Vector2d(rib_reach * 0.5, 0), DiagramStroke::kDashed, ""});
  spec.lines.push_back({s_h, side(p_W_hinge0 + rib_reach * rib0_x), DiagramStroke::kLink, "rib 0"});
  if ((s_a - s_m).norm() > 1e-6) spec.lines.push_back({s_m, s_a, DiagramStroke::kLink, ""});
  // named as texts, so that the CSV's points are the top view's, one a label
  spec.joints.push_back({s_h, "", true, -1.5707963267948966});
  spec.joints.push_back({s_a, "", false, 0});
  spec.texts.push_back({s_h + Vector2d(16, -14), "p₆"});
  spec.texts.push_back({s_a + Vector2d(16, -12), "A"});
  axis(s_a, side_dir(loop.u1_W), "u₁");
  axis(s_a, side_dir(loop.n_W), "u₂");
  spec.angles.push_back({s_h, 0, beta_rad, 60, "β = " + Fixed(beta_rad / kDeg, 1) + "°"});
  spec.dimensions.push_back({s_h, s_m, 22, "dₘ = " + mm(params.mount_distance_mm)});
  spec.dimensions.push_back({s_axis, s_h, 26, mm(params.hinge_radius_mm)});
  spec.texts.push_back({s_axis + Vector2d(0, 104), "hub axis"});
  spec.texts.push_back({s_h + Vector2d(rib_reach * 0.45, -40), "rib 0's radial plane"});
  spec.texts.push_back({Vector2d((top_half_width + side_origin.x()) / 2, -80),
                        "7 links, 6 revolutes (p₆, u₁, u₂, u₃, u₄, p₆′) and the slider P:  6(7 − 1) − 5·7 = 1 DOF"});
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
  if (animation.ring()) {
    // the ring's ribs at the six-bar's rib angle at the drive's midpoint, as SolveRing drives them
    diagrams.push_back({"fig4_1_seven_bar", SevenBarDiagram(*animation.ring(), kPi - mid.rocker_rad)});
  }
  return diagrams;
}

using NamedPlots = std::vector<std::pair<std::string, PlotSpec>>;
using NamedDiagrams = std::vector<std::pair<std::string, DiagramSpec>>;

NamedPlots ScenePlots(const SceneDesc& scene, const AntennaAnimation& animation) {
  return animation.release() ? ReleasePlots(*animation.release()) : SixBarPlots(scene, animation);
}

NamedDiagrams SceneDiagrams(const SceneDesc& scene, const AntennaAnimation& animation) {
  return animation.release() ? NamedDiagrams{} : SixBarDiagrams(scene, animation);
}

}  // namespace

std::vector<PlotFile> PlotFiles(const SceneDesc& scene, const AntennaAnimation& animation, std::size_t* count) {
  const NamedPlots plots = ScenePlots(scene, animation);
  const NamedDiagrams diagrams = SceneDiagrams(scene, animation);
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

std::vector<std::string> ScenePlotNames(const SceneDesc& scene, const AntennaAnimation& animation) {
  std::vector<std::string> names;
  for (const auto& named : ScenePlots(scene, animation)) names.push_back(named.first);
  return names;
}

std::vector<std::string> SceneDiagramNames(const SceneDesc& scene, const AntennaAnimation& animation) {
  std::vector<std::string> names;
  for (const auto& named : SceneDiagrams(scene, animation)) names.push_back(named.first);
  return names;
}

std::optional<PlotSpec> ScenePlotSpec(const SceneDesc& scene, const AntennaAnimation& animation,
                                      const std::string& name) {
  for (auto& named : ScenePlots(scene, animation)) {
    if (named.first == name) return std::move(named.second);
  }
  return std::nullopt;
}

std::optional<DiagramSpec> SceneDiagramSpec(const SceneDesc& scene, const AntennaAnimation& animation,
                                            const std::string& name) {
  for (auto& named : SceneDiagrams(scene, animation)) {
    if (named.first == name) return std::move(named.second);
  }
  return std::nullopt;
}

}  // namespace unfurl
