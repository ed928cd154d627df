// The scenes' plots and diagrams (src/app/plot_files.cpp) and data (scene_sampling.cpp): Fig. 4.1's
// drawing against the ring's solver, every diagram's labels clear of each other and inside the
// picture, the faults once seen in Fig. 3.1 (p3's label in the slider block, p6's ground symbol in
// theta0's arc), plots by name, and the composites' table.
#include "app/plot_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "app/scene_sampling.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Loaded {
  SceneDesc scene;
  std::unique_ptr<AntennaAnimation> animation;
};

Loaded Load(const std::string& name) {
  Loaded loaded;
  loaded.scene = LoadScene(std::string(UNFURL_SOURCE_DIR) + "/scenes/" + name + ".toml");
  loaded.animation = std::make_unique<AntennaAnimation>(loaded.scene);
  return loaded;
}

const DiagramJoint& JointNamed(const DiagramSpec& spec, const std::string& label) {
  for (const DiagramJoint& j : spec.joints) {
    if (j.label == label) return j;
  }
  ADD_FAILURE() << "no joint " << label;
  return spec.joints.front();
}

// the CSV's rows as label -> point
std::map<std::string, Eigen::Vector2d> CsvPoints(const std::string& csv) {
  std::map<std::string, Eigen::Vector2d> points;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "label,x_mm,y_mm");
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.rfind(',');
    EXPECT_EQ(points.count(line.substr(0, a)), 0u) << "label twice: " << line;
    points[line.substr(0, a)] = Eigen::Vector2d(std::stod(line.substr(a + 1, b - a - 1)), std::stod(line.substr(b + 1)));
  }
  return points;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Fig. 4.1 at the drive's midpoint: its points are the ring's at that instant, as the general
// solver finds them (not the closed form the drawing is built from)
TEST(PlotFilesTest, SevenBarDiagramIsTheRingAtTheDrawnInstant) {
  const Loaded s = Load("seven_bar");
  const std::optional<DiagramSpec> spec = SceneDiagramSpec(s.scene, *s.animation, "fig4_1_seven_bar");
  ASSERT_TRUE(spec.has_value());
  const SevenBarParams& ring = *s.animation->ring();
  const double t_mid = s.animation->TimeAt(0.5);
  const RingRun run = SolveRing(s.scene, *s.animation, {t_mid});
  ASSERT_EQ(run.samples.size(), 1u);
  const double beta_rad = run.samples[0].rib_deg[0] * kPi / 180;

  const std::map<std::string, Eigen::Vector2d> csv = CsvPoints(DiagramCsv(*spec));
  for (const char* label : {"p₆", "p₆′", "A", "B", "P"}) ASSERT_EQ(csv.count(label), 1u) << label;
  const Eigen::Vector2d h0 = csv.at("p₆"), h1 = csv.at("p₆′"), a = csv.at("A"), b = csv.at("B");
  // the hinges on the hub's circle (the hub axis at the drawing's origin), 360/N apart
  EXPECT_NEAR(h0.norm(), ring.hinge_radius_mm, 1e-9);
  EXPECT_NEAR(h1.norm(), ring.hinge_radius_mm, 1e-9);
  EXPECT_NEAR(std::acos(h0.normalized().dot(h1.normalized())), 2 * kPi / ring.ribs, 1e-9);
  // the leg: the slider's position the solver gives, and the block on it
  EXPECT_NEAR((b - a).norm(), run.samples[0].slider_mm[0], 1e-6);
  EXPECT_NEAR(Cross(b - a, csv.at("P") - a), 0, 1e-6);
  // the U centres stand mount_offset off their ribs' planes, toward each other, and
  // (70 + d_m cos beta) out along them
  EXPECT_NEAR(std::abs(Cross(h0.normalized(), a)), ring.mount_offset_mm, 1e-9);
  EXPECT_NEAR(std::abs(Cross(h1.normalized(), b)), ring.mount_offset_mm, 1e-9);
  EXPECT_NEAR(a.dot(h0.normalized()), ring.hinge_radius_mm + ring.mount_distance_mm * std::cos(beta_rad), 1e-6);
  EXPECT_NEAR(b.dot(h1.normalized()), ring.hinge_radius_mm + ring.mount_distance_mm * std::cos(beta_rad), 1e-6);
  EXPECT_LT((a - b).norm(), (h0.normalized() * a.dot(h0.normalized()) - h1.normalized() * b.dot(h1.normalized())).norm());

  // the side view: the rib at beta from the radial direction, d_m long to its mount, the hinge
  // its radius from the hub axis, level with it
  bool saw_dm = false, saw_radius = false;
  for (const DiagramDimension& d : spec->dimensions) {
    if (d.text.rfind("dₘ = ", 0) == 0) {
      saw_dm = true;
      EXPECT_NEAR((d.b_mm - d.a_mm).norm(), ring.mount_distance_mm, 1e-9);
      EXPECT_NEAR(std::atan2(d.b_mm.y() - d.a_mm.y(), d.b_mm.x() - d.a_mm.x()), beta_rad, 1e-6);
    }
    if (d.text == "70 mm" && std::abs(d.b_mm.y() - d.a_mm.y()) < 1e-9) {
      saw_radius = true;
      EXPECT_NEAR(d.b_mm.x() - d.a_mm.x(), ring.hinge_radius_mm, 1e-9);
    }
  }
  EXPECT_TRUE(saw_dm);
  EXPECT_TRUE(saw_radius);
  // six revolutes and a slider: p6 twice (ground), A and B with two axes each
  int ground = 0;
  for (const DiagramJoint& j : spec->joints) ground += j.ground ? 1 : 0;
  EXPECT_EQ(ground, 3);  // the two hinges from above, rib 0's from the side
  int axes = 0;
  for (const DiagramLine& l : spec->lines) axes += l.stroke == DiagramStroke::kAxis ? 1 : 0;
  EXPECT_GE(axes, 8);
  ASSERT_EQ(spec->sliders.size(), 1u);
  EXPECT_FALSE(spec->sliders[0].ground);  // the guide rides on the leg, not on the hub
  EXPECT_NE(spec->title.find("Fig. 4.1"), std::string::npos);
  (void)JointNamed(*spec, "A");
}

bool Overlap(const DiagramLabelBox& a, const DiagramLabelBox& b) {
  return std::min(a.x1_px, b.x1_px) > std::max(a.x0_px, b.x0_px) && std::min(a.y1_px, b.y1_px) > std::max(a.y0_px, b.y0_px);
}

// every diagram of every scene that has diagrams: no two labels overlap, and each lies inside the
// picture
TEST(PlotFilesTest, EveryDiagramsLabelsAreClearOfEachOtherAndInsideThePicture) {
  for (const char* name : {"six_bar", "six_bar_linkage", "seven_bar"}) {
    const Loaded s = Load(name);
    const std::vector<std::string> diagrams = SceneDiagramNames(s.scene, *s.animation);
    EXPECT_GE(diagrams.size(), 2u) << name;
    for (const std::string& diagram : diagrams) {
      const DiagramSpec spec = *SceneDiagramSpec(s.scene, *s.animation, diagram);
      const DiagramPlacement placement = PlaceDiagram(spec);
      for (std::size_t i = 0; i < placement.labels.size(); ++i) {
        const DiagramLabelBox& l = placement.labels[i];
        EXPECT_TRUE(l.x0_px >= 0 && l.y0_px >= 0 && l.x1_px <= spec.width_px && l.y1_px <= spec.height_px)
            << name << " " << diagram << ": '" << l.text << "' leaves the picture";
        for (std::size_t k = 0; k < i; ++k) {
          EXPECT_FALSE(Overlap(l, placement.labels[k]))
              << name << " " << diagram << ": '" << l.text << "' overlaps '" << placement.labels[k].text << "'";
        }
      }
    }
  }
}

// Fig. 3.1: p3's label outside the slider block, p6's ground symbol clear of theta0's arc
TEST(PlotFilesTest, ConfigurationDiagramKeepsP3sLabelAndP6sGroundClear) {
  const Loaded s = Load("six_bar");
  for (const char* diagram : {"fig3_1_configuration", "fig3_2_dimensions"}) {
    const DiagramSpec spec = *SceneDiagramSpec(s.scene, *s.animation, diagram);
    const DiagramPlacement placement = PlaceDiagram(spec);
    ASSERT_EQ(placement.slider_blocks_px.size(), 1u);
    Eigen::Vector2d lo = placement.slider_blocks_px[0][0], hi = lo;
    for (const Eigen::Vector2d& q : placement.slider_blocks_px[0]) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    bool saw_p3 = false;
    for (const DiagramLabelBox& l : placement.labels) {
      if (l.text != "p₃") continue;
      saw_p3 = true;
      const bool hits = std::min(l.x1_px, hi.x()) > std::max(l.x0_px, lo.x()) && std::min(l.y1_px, hi.y()) > std::max(l.y0_px, lo.y());
      EXPECT_FALSE(hits) << diagram << ": p₃'s label [" << l.x0_px << ", " << l.x1_px << "] x [" << l.y0_px << ", "
                         << l.y1_px << "] is on the slider block";
    }
    EXPECT_TRUE(saw_p3) << diagram;
    // theta0's arc is the last angle, p6 the second ground joint
    ASSERT_EQ(placement.ground_symbols_px.size(), 2u);
    ASSERT_FALSE(placement.angle_arcs_px.empty());
    ASSERT_EQ(spec.angles.back().label.rfind("θ₀", 0), 0u);
    const std::vector<Eigen::Vector2d>& arc = placement.angle_arcs_px.back();
    const std::vector<Eigen::Vector2d>& ground = placement.ground_symbols_px[1];
    double nearest = HUGE_VAL;
    for (const Eigen::Vector2d& p : arc) {
      for (const Eigen::Vector2d& q : ground) nearest = std::min(nearest, (p - q).norm());
    }
    EXPECT_GT(nearest, 4.0) << diagram << ": p₆'s ground symbol is " << nearest << " px from θ₀'s arc";
    // and the symbol lies outside the sector the arc sweeps: its base's middle direction
    const Eigen::Vector2d p6 = placement.layout.ToPixel(JointNamed(spec, "p₆").p_mm);
    const Eigen::Vector2d base = (ground[3] + ground[4]) / 2 - p6;
    double direction = std::atan2(-base.y(), base.x()) - spec.angles.back().from_rad;
    direction = std::fmod(std::fmod(direction, 2 * kPi) + 2 * kPi, 2 * kPi);
    EXPECT_GT(direction, spec.angles.back().to_rad - spec.angles.back().from_rad) << diagram;
  }
}

// every plot by its name, as PlotFiles draws it; none for a name the scene does not plot
TEST(PlotFilesTest, ScenePlotSpecGivesEachPlotByName) {
  const Loaded s = Load("seven_bar");
  const std::vector<std::string> names = ScenePlotNames(s.scene, *s.animation);
  for (const char* expected : {"fig3_3_displacement", "a3_velocity", "a3_link_lengths", "a3_acceleration",
                               "fig3_12_torque", "fig4_5_slider_position", "fig4_6_slider_velocity"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const std::string& name : names) {
    const std::optional<PlotSpec> spec = ScenePlotSpec(s.scene, *s.animation, name);
    ASSERT_TRUE(spec.has_value()) << name;
    // axes with their units, a title
    EXPECT_NE(spec->x.label.find(" ("), std::string::npos) << name << ": " << spec->x.label;
    EXPECT_NE(spec->y.label.find(" ("), std::string::npos) << name << ": " << spec->y.label;
    EXPECT_FALSE(spec->title.empty()) << name;
    EXPECT_FALSE(spec->series.empty()) << name;
  }
  EXPECT_FALSE(ScenePlotSpec(s.scene, *s.animation, "fig9_9_nothing").has_value());
  EXPECT_FALSE(SceneDiagramSpec(s.scene, *s.animation, "fig3_3_displacement").has_value());
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// solve's table, and the composites' with the rates at the move's ends taken from inside it
TEST(SceneDataTest, RatesAtTheMovesEndsFromInsideForTheComposites) {
  const SceneDesc scene = LoadScene(std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar_linkage.toml");
  const AntennaAnimation animation(scene);
  const std::vector<double> times = SceneSampleTimes(scene, animation);
  const DataTable solve = SceneData(scene, animation, times);
  const DataTable inside = SceneData(scene, animation, times, true);
  ASSERT_EQ(solve.columns, inside.columns);
  ASSERT_EQ(solve.rows.size(), 161u);  // t = 0, 0.05, ..., 8 s
  const int x_dot = solve.Column("x_dot_mm_s"), theta0_dot = solve.Column("theta0_dot_deg_s");
  const int x = solve.Column("x_mm");
  ASSERT_GT(x_dot, 0);
  // at the last instant solve says the hold's zero; inside the move the slider still runs at
  // about the last sample's 13.1 mm/s
  EXPECT_EQ(solve.rows.back()[static_cast<std::size_t>(x_dot)], 0.0);
  EXPECT_NEAR(inside.rows.back()[static_cast<std::size_t>(x_dot)], inside.rows[159][static_cast<std::size_t>(x_dot)], 0.1);
  EXPECT_GT(inside.rows.front()[static_cast<std::size_t>(theta0_dot)], 2.0);  // the crank turns from t = 0
  // positions are the same either way, and so is every row in between
  EXPECT_EQ(solve.rows.back()[static_cast<std::size_t>(x)], inside.rows.back()[static_cast<std::size_t>(x)]);
  EXPECT_EQ(solve.rows[80], inside.rows[80]);
  EXPECT_EQ(solve.Csv().substr(0, 9), "t_s,theta");
}

}  // namespace
}  // namespace unfurl
