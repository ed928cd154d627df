// Every bad-input path of the command line, run through build/unfurl: exit code 2 and a one-line
// message naming the file and line. None of these needs a GL context.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "app/run_unfurl.h"
#include "image/png.h"

namespace unfurl {
namespace {

using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// The default scene with its asset paths made absolute, with `from` replaced by `to`.
std::string SceneVariant(const std::string& from, const std::string& to) {
  std::string text = ReadText(std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar.toml");
  const std::string assets = std::string(UNFURL_SOURCE_DIR) + "/assets/";
  for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/")) {
    text.replace(at, 10, assets);
  }
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

// 1-based line of the first occurrence of `needle` in `text`
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

void ExpectOneLine(const RunResult& r) {
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliTest, HelpAndVersion) {
  RunResult r = RunUnfurl("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("unfurl render [SCENE]"), std::string::npos);
  r = RunUnfurl("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(std::regex_match(r.out, std::regex("unfurl [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
  for (const char* command : {"render", "still", "solve", "plot", "check", "diff", "assets", "assemble"}) {
    r = RunUnfurl(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_EQ(r.out.rfind(std::string("usage: unfurl ") + command, 0), 0u) << r.out;
    r = RunUnfurl(std::string(command) + " --version");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_EQ(r.out.rfind("unfurl ", 0), 0u) << r.out;
  }
}

TEST(CliTest, UnknownCommandAndOption) {
  RunResult r = RunUnfurl("rendr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: unknown command 'rendr'; did you mean 'render'? (unfurl --help lists them)\n");
  r = RunUnfurl("render --sizee 640x360");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: unknown option '--sizee' for 'unfurl render'; did you mean '--size'?\n");
  r = RunUnfurl("render --frames");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: option '--frames' needs a value\n");
}

TEST(CliTest, BadSizeAndFrames) {
  RunResult r = RunUnfurl("render --size 0x0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --size: width and height must be in 16..8192, got 0x0\n");
  r = RunUnfurl("render --size big");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --size: expected WIDTHxHEIGHT such as 640x360, got 'big'\n");
  r = RunUnfurl("render --frames 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --frames: must be in 1..100000, got 0\n");
  r = RunUnfurl("render --png-level 10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --png-level: must be in 0..9, got 10\n");
  r = RunUnfurl("still scenes/six_bar.toml --at 1 --png-level x -o /tmp/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --png-level: expected a whole number, got 'x'\n");
  r = RunUnfurl("still scenes/six_bar.toml --at 1.5 -o /tmp/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --at: must be in 0..1, got 1.5\n");
  r = RunUnfurl("render --view top");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --view: scene scenes/six_bar.toml has no view 'top' (it has: iso, review, latch, six_bar_rope, "
                   "mechanism; composites: deployment_plots)\n");
}

TEST(CliTest, MissingSceneFile) {
  const RunResult r = RunUnfurl("check /nonexistent/scene.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/nonexistent/scene.toml: error: cannot open scene file: No such file or directory\n");
}

TEST(CliTest, MalformedToml) {
  const std::string path = WriteText(ScratchDir("cli_malformed") / "s.toml", "[scene]\nname = \"a\n");
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  ExpectOneLine(r);
  EXPECT_EQ(r.err.rfind(path + ":2:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(": error: "), std::string::npos) << r.err;
}

// `unfurl check` on the default scene with `from` replaced by `to`: the result and where `to` is
struct Variant {
  std::string path;
  std::string where;  // "<path>:<line of to>:"
  RunResult result;
};
Variant CheckVariant(const std::string& scratch, const std::string& from, const std::string& to) {
  const std::string text = SceneVariant(from, to);
  Variant v;
  v.path = WriteText(ScratchDir(scratch) / "s.toml", text);
  v.where = v.path + ":" + std::to_string(LineOf(text, to)) + ":";
  v.result = RunUnfurl("check " + v.path);
  return v;
}

TEST(CliTest, UnknownKeySuggestsTheNearest) {
  const Variant v = CheckVariant("cli_unknown_key", "L2_mm = 70.0", "L3_mm = 70.0");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_EQ(v.result.err, v.where + "1: error: unknown key 'L3_mm' in [mechanism]; did you mean 'L2_mm'?\n");
}

TEST(CliTest, NegativeLength) {
  const Variant v = CheckVariant("cli_negative", "L0_mm = 60.0", "L0_mm = -60.0");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_EQ(v.result.err, v.where + "9: error: 'L0_mm' must be positive, got -60\n");
}

TEST(CliTest, ZeroSizeInTheScene) {
  const Variant v = CheckVariant("cli_zero_width", "width = 960", "width = 0");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_EQ(v.result.err, v.where + "9: error: 'width' must be in [16, 8192], got 0\n");
}

TEST(CliTest, MissingMeshFile) {
  const Variant v = CheckVariant("cli_missing_mesh", "rib.glb", "no_such_rib.glb");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_EQ(v.result.err, v.where + "8: error: " + UNFURL_SOURCE_DIR +
                              "/assets/no_such_rib.glb: cannot open mesh file\n");
}

TEST(CliTest, CorruptMeshFile) {
  const std::filesystem::path dir = ScratchDir("cli_corrupt_mesh");
  const std::string mesh = WriteText(dir / "rib.glb", "glTF this is not a real binary glTF file");
  const std::string text = SceneVariant(std::string(UNFURL_SOURCE_DIR) + "/assets/rib.glb", mesh);
  const std::string path = WriteText(dir / "s.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  ExpectOneLine(r);
  const std::string prefix = path + ":" + std::to_string(LineOf(text, mesh)) + ":8: error: " + mesh +
                             ": mesh import failed: ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
}

TEST(CliTest, LinkageThatCannotClose) {
  std::string text = SceneVariant("L4_mm = 210.0", "L4_mm = 30.0");
  const std::size_t at = text.find("L5_mm = 150.0");
  text.replace(at, 13, "L5_mm = 100.0");
  const std::string path = WriteText(ScratchDir("cli_open_linkage") / "s.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":" + std::to_string(LineOf(text, "[mechanism]")) +
                       ":1: error: linkage cannot close at t = 0.000 s: four-bar cannot close: "
                       "|p6 - p4| = 144.586 mm is outside [|L4 - L5|, L4 + L5] = [70.000, 130.000] mm "
                       "(joints p4, p5, p6)\n");
}

TEST(CliTest, DriveThatLeavesTheFeasibleInterval) {
  // 9 deg/s for 9 s reaches 81 deg; the four-bar toggles at 76.051 deg, t = 76.051 / 9 = 8.450 s
  const Variant v = CheckVariant("cli_drive_leaves", "t_end_s = 8.0", "t_end_s = 9.0");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_EQ(v.result.err, v.where + "11: error: the drive leaves the feasible interval theta1 in "
                              "[-126.051, 76.051] deg at t = 8.450 s (theta1 = 76.051 deg; it ends at "
                              "81.000 deg): four-bar toggle: coupler and rocker stretched in line, "
                              "|p6 - p4| = L4 + L5 (joints p4, p5, p6)\n");
}

TEST(CliTest, LinkageThatNeverCloses) {
  // L4 + L5 = 40 mm cannot span the four-bar's diagonal, at least L6 - L1 = 107.8 mm
  std::string text = SceneVariant("L4_mm = 210.0", "L4_mm = 20.0");
  text.replace(text.find("L5_mm = 150.0"), 13, "L5_mm = 20.0");
  const std::string path = WriteText(ScratchDir("cli_never_closes") / "s.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":" + std::to_string(LineOf(text, "[mechanism]")) +
                       ":1: error: linkage never closes: the four-bar never closes: |p6 - p4| ranges "
                       "over [107.843, 457.843] mm and coupler and rocker reach only [0.000, 40.000] mm "
                       "(joints p4, p5, p6)\n");
}

TEST(CliTest, SliderDriveFromTheDeadCentreIsRefused) {
  // x = 70 mm is theta1 = 0, where crank and rod are in line: a rope on the slider cannot start there
  std::string text = SceneVariant("theta1_start_deg = 0.0", "driver = \"x\"\nx_start_mm = 70.0");
  const std::string path = WriteText(ScratchDir("cli_dead_centre") / "s.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":" + std::to_string(LineOf(text, "x_start_mm")) +
                       ":14: error: linkage cannot follow the drive at t = 0.000 s: slider-crank dead "
                       "centre at x = 70.000 mm (theta1 = 0.000 deg): crank and rod in line, the slider "
                       "cannot turn the crank (joints p1, p2, p3)\n");
}

// The seven-bar ring (scenes/seven_bar.toml): mobility 1 by rank although Kutzbach counts 0, ribs
// in step when nominal, out of step when one axis is tilted, and the scene's mistakes named.
TEST(CliTest, SevenBarRingReportsItsMobilityByRank) {
  const RunResult r = RunUnfurl("check scenes/seven_bar.toml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("seven-bar ring: 8 loops, 240 coordinates, 240 joint equations: Kutzbach 0, "
                       "rank 239, mobility 1 (1 redundant)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("ribs out of step by at most 0.000000 deg"), std::string::npos) << r.out;
}

TEST(CliTest, SevenBarSolveWritesEveryRibAndSlider) {
  const RunResult r = RunUnfurl("solve scenes/seven_bar.toml --samples 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header = r.out.substr(0, r.out.find('\n'));
  EXPECT_NE(header.find(",ring_rib0_deg,ring_rib1_deg,"), std::string::npos) << header;
  EXPECT_NE(header.find(",ring_slider7_mm,ring_slider7_mm_s,ring_out_of_step_deg"), std::string::npos) << header;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  // the stowed rib stands 180 - 103.317 = 76.683 deg above the radial line; with the joints 25 mm
  // off the panels' mid-planes the leg is 2 [(70 + 400 cos 76.683) sin 22.5 - 25 cos 22.5] = 77.900 mm
  EXPECT_NE(r.out.find(",76.682868,76.682868,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(",77.899765,"), std::string::npos) << r.out;
}

TEST(CliTest, TiltedAxisPutsRibsOutOfStep) {
  const std::string base = SceneVariant("", "") + "\n[[ring_perturbation]]\njoint = \"loop3_u1\"\n"
                           "kind = \"axis_tilt\"\ndirection = [1.0, 0.0, 0.0]\namount = ";
  const std::filesystem::path dir = ScratchDir("cli_ring_tilt");
  std::string seven = base;
  seven.replace(seven.find("name = \"six_bar\""), 16, "name = \"tilt\"");
  const std::string ring =
      "[ring]\nmount_distance_mm = 400.0\nmobility = 1\n\n";
  seven.insert(seven.find("[render]"), ring);
  auto spread = [&](const std::string& amount) {
    const std::string path = WriteText(dir / ("s" + amount + ".toml"), seven + amount + "\n");
    const RunResult r = RunUnfurl("check " + path);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::size_t at = r.out.find("out of step by at most ");
    return at == std::string::npos ? -1.0 : std::stod(r.out.substr(at + 23));
  };
  const double small = spread("0.1"), large = spread("0.2");
  EXPECT_GT(small, 0.01);       // docs/seven-bar.md: 0.0311 deg for 0.1 deg out of the rib's plane
  EXPECT_NEAR(large / small, 2.0, 0.05);
  // a joint that does not exist is named with the scene line
  const std::string bad = seven + "0.1\n";
  std::string text = bad;
  text.replace(text.find("loop3_u1"), 8, "loop3_u9");
  const std::string path = WriteText(dir / "bad.toml", text);
  const RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":" + std::to_string(LineOf(text, "loop3_u9")) +
                       ":9: error: joint 'loop3_u9': no such joint to perturb\n");
}

TEST(CliTest, RingMobilityOtherThanTheSceneSaysIsRefused) {
  const Variant v = CheckVariant("cli_ring_mobility", "\n[render]", "\n[ring]\nmobility = 2\n\n[render]");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_NE(v.result.err.find(":12: error: the seven-bar ring's Jacobian has rank 239 of 240 coordinates: "
                              "mobility 1, not the 2 the scene expects\n"),
            std::string::npos)
      << v.result.err;
}

TEST(CliTest, OutputFolderThatCannotBeCreated) {
  const RunResult r = RunUnfurl("render --out /dev/null/out --frames 1 --size 32x32");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/dev/null/out: error: cannot create output folder: Not a directory\n");
}

TEST(CliTest, CheckSummarisesTheDefaultScene) {
  const RunResult r = RunUnfurl("check scenes/six_bar.toml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rocker (rib) 103.32 -> 179.43 deg, theta0 213.32 -> 289.43 deg, "
                       "x 70.00 -> 140.92 mm"),
            std::string::npos)
      << r.out;
  // the interval in closed form: theta3 = +-acos((L1^2 + L6^2 - (L4 + L5)^2) / (2 L1 L6)) = +-101.051
  // deg, theta1 = theta3 - 25 deg
  EXPECT_NE(r.out.find("feasible theta1: [-126.051, 76.051] deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mobility 1 (Grubler 3 (6 - 1) - 2 * 7 - 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("four-bar triple-rocker (non-Grashof)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("slider-crank dead centre at theta1 = 0.000 deg"), std::string::npos) << r.out;
  // docs/rope-pulley.md: 2635.558 mm of loop stowed, 1810.397 deployed
  EXPECT_NE(r.out.find("rope: loop 2635.558 -> 1810.397 mm, the motor winds in 825.161 mm"),
            std::string::npos)
      << r.out;
}

TEST(CliTest, RopeThatCannotPullTheSlidersOutIsRefused) {
  // fixed pulleys at 150 mm sit inside the stowed sliders (140 mm and the pulley's 10 mm)
  const Variant v = CheckVariant("cli_rope", "fixed_radius_mm = 234.3", "fixed_radius_mm = 150.0");
  EXPECT_EQ(v.result.exit_code, 2);
  EXPECT_EQ(v.result.out, "");
  EXPECT_EQ(v.result.err.rfind(v.path + ":" + std::to_string(LineOf(SceneVariant("", ""), "[rope]")) +
                                   ":1: error: rope cannot be routed at t = 0.000 s: slider pulley S0 "
                                   "lies outside the line between",
                               0),
            0u)
      << v.result.err;
}

TEST(CliTest, SolveWritesTheThesisRun) {
  const std::filesystem::path dir = ScratchDir("cli_solve");
  const RunResult r = RunUnfurl("solve scenes/six_bar.toml --csv " + (dir / "six_bar.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = ReadText(dir / "six_bar.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 162);  // header and 161 samples, every 0.05 s
  EXPECT_EQ(csv.rfind("t_s,theta1_deg,theta2_deg,theta3_deg,theta0_deg,x_mm,x_dot_mm_s,x_ddot_mm_s2,"
                      "theta0_dot_deg_s,theta0_ddot_deg_s2,transmission_deg,p2_x_mm,p2_y_mm,p3_x_mm,"
                      "p3_y_mm,p4_x_mm,p4_y_mm,p5_x_mm,p5_y_mm,p6_x_mm,p6_y_mm,rocker_deg,"
                      "rib_moment_Nmm,crank_torque_Nmm,rope_loop_mm,rope_speed_mm_s\n",
                      0),
            0u);
  // the MATLAB run's first and last rows: x from 70 mm, and theta0 = 2 pi - ((gamma - phi) + (alpha + beta))
  EXPECT_NE(csv.find("\n0.000000,0.000000,0.000000,25.000000,213.317132,70.000000,"), std::string::npos);
  EXPECT_NE(csv.find("\n0.050000,0.450000,"), std::string::npos);
  EXPECT_NE(csv.find("\n8.000000,72.000000,54.606282,97.000000,289.428493,140.915554,"), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  // --samples spreads N samples evenly
  const RunResult n = RunUnfurl("solve scenes/six_bar.toml --samples 5");
  EXPECT_EQ(n.exit_code, 0) << n.err;
  EXPECT_EQ(std::count(n.out.begin(), n.out.end(), '\n'), 6);
  EXPECT_NE(n.out.find("\n2.000000,18.000000,"), std::string::npos) << n.out;
}

// The thesis's MATLAB run from the scene made for it: t = 0:0.05:8, x from 70 mm rising with theta1.
TEST(CliTest, SolveReproducesTheMatlabRunOfTheLinkageScene) {
  const std::filesystem::path dir = ScratchDir("cli_solve_linkage");
  const RunResult r = RunUnfurl("solve scenes/six_bar_linkage.toml --csv " + (dir / "run.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(ReadText(dir / "run.csv"));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  double last_x = -1;
  while (std::getline(csv, line)) {
    std::vector<double> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_GE(cells.size(), 21u);
    for (double v : cells) ASSERT_TRUE(std::isfinite(v)) << line;
    EXPECT_NEAR(cells[0], 0.05 * rows, 1e-9);  // t_s
    EXPECT_NEAR(cells[1], 0.45 * rows, 1e-9);  // theta1_deg = 9 deg/s * t
    if (rows == 0) {
      EXPECT_NEAR(cells[5], 70.0, 1e-9);  // x_mm starts at 70
    } else {
      EXPECT_GT(cells[5], last_x);  // and rises as theta1 opens
    }
    last_x = cells[5];
    ++rows;
  }
  EXPECT_EQ(rows, 161);
  EXPECT_NEAR(last_x, 140.915554, 1e-6);
}

// `unfurl plot`: every plot as PNG and SVG with its CSV, listed in the manifest beside what an
// earlier `render` wrote there (no GL needed: plots are Cairo).
TEST(CliTest, PlotWritesPngSvgAndCsvAndKeepsTheManifestWhole) {
  const std::filesystem::path dir = ScratchDir("cli_plot");
  WriteText(dir / "manifest.json", "");  // an empty earlier manifest is no obstacle
  const RunResult r = RunUnfurl("plot scenes/seven_bar.toml --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, dir.string() + ": 15 plots (PNG and SVG) with their data (CSV) and manifest.json\n");
  // the mechanism diagrams beside them (Figs 3.1, 3.2, 4.1, A.1, A.2), their points as CSV
  for (const char* name : {"fig3_1_configuration", "fig3_2_dimensions", "fig4_1_seven_bar", "figA_1_rope_pulley",
                           "figA_2_pulley_angles"}) {
    EXPECT_GT(ReadPng((dir / "plots" / (std::string(name) + ".png")).string()).width, 0) << name;
    EXPECT_EQ(ReadText(dir / "plots" / (std::string(name) + ".svg")).rfind("<?xml", 0), 0u) << name;
    EXPECT_EQ(ReadText(dir / "data" / (std::string(name) + ".csv")).rfind("label,x_mm,y_mm\n", 0), 0u) << name;
  }
  EXPECT_NE(ReadText(dir / "plots" / "fig3_2_dimensions.svg").find("L₀ = 60 mm"), std::string::npos);
  // Fig. 4.1 with the scene's ring: the mount 400 mm along the rib, 25 mm off its plane
  const std::string fig4_1 = ReadText(dir / "plots" / "fig4_1_seven_bar.svg");
  EXPECT_NE(fig4_1.find("dₘ = 400 mm"), std::string::npos);
  EXPECT_NE(fig4_1.find("oₘ = 25 mm"), std::string::npos);
  EXPECT_EQ(ReadText(dir / "data" / "fig4_1_seven_bar.csv").rfind("label,x_mm,y_mm\np₆,", 0), 0u);
  for (const char* name : {"fig3_3_displacement", "a3_velocity", "a3_link_lengths", "a3_acceleration",
                           "a3_x_acceleration", "a3_theta0_acceleration", "fig3_12_torque", "rope_speed",
                           "fig4_5_slider_position", "fig4_6_slider_velocity"}) {
    const Image png = ReadPng((dir / "plots" / (std::string(name) + ".png")).string());
    EXPECT_EQ(png.width, 960) << name;
    EXPECT_EQ(ReadText(dir / "plots" / (std::string(name) + ".svg")).rfind("<?xml", 0), 0u) << name;
    EXPECT_FALSE(ReadText(dir / "data" / (std::string(name) + ".csv")).empty()) << name;
  }
  // Fig. 3.3's data: x from 70 mm at theta0 = 213.317 deg
  const std::string csv = ReadText(dir / "data" / "fig3_3_displacement.csv");
  EXPECT_NE(csv.find("213.31713"), std::string::npos) << csv.substr(0, 200);
  const std::string manifest = ReadText(dir / "manifest.json");
  EXPECT_NE(manifest.find("\"path\": \"plots/fig4_6_slider_velocity.svg\""), std::string::npos);
  // a scene without a ring draws no ring plots
  const RunResult six = RunUnfurl("plot scenes/six_bar_linkage.toml --out " + (dir / "linkage").string());
  ASSERT_EQ(six.exit_code, 0) << six.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "linkage" / "plots" / "fig4_5_slider_position.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "linkage" / "plots" / "fig4_1_seven_bar.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "linkage" / "plots" / "fig3_3_displacement.svg"));
}

// The torsion-spring release (scenes/two_rib_fixture.toml): simulated once, reported by check,
// written by solve with the columns, plotted; rib 1's rope is 1 mm longer.
TEST(CliTest, TwoRibFixtureReleasesAndLatchesBothRibs) {
  RunResult r = RunUnfurl("check scenes/two_rib_fixture.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("k = 418.24 N mm/rad"), std::string::npos) << r.out;  // docs/torsion-spring.md
  EXPECT_NE(r.out.find("2 of 2 ribs latched"), std::string::npos) << r.out;
  r = RunUnfurl("solve scenes/two_rib_fixture.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(r.out);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,payout_mm,rib0_deg,rib0_rate_deg_s,rope0_N,spring0_Nmm,energy0_Nmm,latched0,"
                  "rib1_deg,rib1_rate_deg_s,rope1_N,spring1_Nmm,energy1_Nmm,latched1");
  double peak0 = 0, peak1 = 0;
  std::vector<double> last;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_EQ(cells.size(), 14u);
    for (double v : cells) ASSERT_TRUE(std::isfinite(v)) << line;
    EXPECT_GE(cells[4], 0.0);  // a rope never pushes
    EXPECT_GE(cells[10], 0.0);
    peak0 = std::max(peak0, cells[4]);
    peak1 = std::max(peak1, cells[10]);
    last = cells;
    ++rows;
  }
  EXPECT_EQ(rows, 10001);  // t = 0, 0.002, ..., 20 s
  // both latched at the deployed angle, at rest
  EXPECT_EQ(last[2], 0.0);
  EXPECT_EQ(last[7], 1.0);
  EXPECT_EQ(last[8], 0.0);
  EXPECT_EQ(last[13], 1.0);
  // the 1 mm longer rope takes up later and harder (docs/torsion-spring.md: 9.99 against 11.95 N)
  EXPECT_GT(peak1, peak0 * 1.05) << peak0 << " " << peak1;
  r = RunUnfurl("plot scenes/two_rib_fixture.toml --out " + ScratchDir("cli_fixture_plot").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": 4 plots (PNG and SVG)"), std::string::npos) << r.out;
}

// The 48-rib antenna (Fig. 5.9): every rib latches at deployed and at rest, no rope pushes, and the
// rib's mass comes from its two meshes.
TEST(CliTest, FortyEightRibAntennaLatchesEveryRib) {
  RunResult r = RunUnfurl("check scenes/antenna_48.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("48 of 48 ribs latched"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from the meshes of 'aluminium rib' at 2.70 g/cm^3, 'honeycomb rib' at 0.25 g/cm^3"),
            std::string::npos) << r.out;
  r = RunUnfurl("solve scenes/antenna_48.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(r.out);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 1 + 48 * 6) << line;
  std::vector<double> last;
  while (std::getline(csv, line)) {
    std::vector<double> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_EQ(cells.size(), 2u + 48 * 6);
    for (std::size_t k = 0; k < 48; ++k) ASSERT_GE(cells[2 + 6 * k + 2], 0.0) << line;
    last = cells;
  }
  ASSERT_FALSE(last.empty());
  for (std::size_t k = 0; k < 48; ++k) {
    EXPECT_EQ(last[2 + 6 * k], 0.0) << k;      // at the deployed angle
    EXPECT_EQ(last[2 + 6 * k + 1], 0.0) << k;  // at rest
    EXPECT_EQ(last[2 + 6 * k + 5], 1.0) << k;  // latched
  }
}

// `check` measures the deployed reflector against the flat-gore closed form and names its gain.
TEST(CliTest, CheckReportsTheReflectorsSurfaceAccuracy) {
  RunResult r = RunUnfurl("check scenes/six_bar.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t at = r.out.find("axial deviation from the design paraboloid: rms ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double rms = std::stod(r.out.substr(at + std::string("axial deviation from the design paraboloid: rms ").size()));
  // eight flat gores of D = 2.4 m, F = 1.6 m: the exact 13.917 mm plus the 25 mm sampling's facets
  EXPECT_NEAR(rms, 13.95, 0.05) << r.out;
  EXPECT_NE(r.out.find("(flat gores, small-angle: 14.6299)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gain at 1.000 GHz"), std::string::npos) << r.out;
  r = RunUnfurl("check scenes/antenna_48.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("N = 48"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(flat gores, small-angle: 0.4064)"), std::string::npos) << r.out;
}

// A gore file that cannot be read, or a gore that is not in the ring, is named at its line.
TEST(CliTest, ReflectorGoreFileMistakesAreNamed) {
  std::string text = ReadText(std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar.toml");
  for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/", at)) {
    text.replace(at, 10, std::string(UNFURL_SOURCE_DIR) + "/assets/");
  }
  const std::filesystem::path dir = ScratchDir("cli_gore_file");
  const std::string from = "edge_sample_mm = 25.0\n";
  std::string missing = text;
  missing.replace(missing.find(from), from.size(), from + "gore_file = \"nowhere.glb\"\n");
  std::string path = WriteText(dir / "missing.toml", missing);
  RunResult r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":" + std::to_string(LineOf(missing, "gore_file")) + ":13: error: " +
                       (dir / "nowhere.glb").string() + ": cannot open mesh file\n");
  std::string index = text;
  index.replace(index.find(from), from.size(),
                from + "gore_file = \"" + std::string(UNFURL_SOURCE_DIR) + "/assets/rib.glb\"\ngore_index = 8\n");
  path = WriteText(dir / "index.toml", index);
  r = RunUnfurl("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":" + std::to_string(LineOf(index, "gore_file")) + ":13: error: gore 8 is not one of the 8 gores\n");
}

TEST(CliTest, DeviationNeedsAReflector) {
  const RunResult r = RunUnfurl("still scenes/six_bar_linkage.toml --at 1 --deviation -o " +
                                (ScratchDir("cli_deviation") / "a.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "scenes/six_bar_linkage.toml: error: --deviation colours the reflector, and the scene has no "
                   "[reflector] table\n");
  EXPECT_FALSE(std::filesystem::exists(ScratchDir("cli_deviation") / "a.png"));
}

TEST(CliTest, ReleaseMistakesAreNamed) {
  std::string text = ReadText(std::string(UNFURL_SOURCE_DIR) + "/scenes/two_rib_fixture.toml");
  for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/", at)) {
    text.replace(at, 10, std::string(UNFURL_SOURCE_DIR) + "/assets/");
  }
  const std::filesystem::path dir = ScratchDir("cli_release_errors");
  auto check = [&](const std::string& from, const std::string& to) {
    std::string variant = text;
    variant.replace(variant.find(from), from.size(), to);
    const std::string path = WriteText(dir / "s.toml", variant);
    RunResult r = RunUnfurl("check " + path);
    EXPECT_EQ(r.exit_code, 2) << from;
    return std::make_pair(r.err, path + ":" + std::to_string(LineOf(variant, to)) + ":");
  };
  auto [err, where] = check("rope_offsets_mm = [0.0, 1.0]", "rope_offsets_mm = [0.0, 1.0, 2.0]");
  EXPECT_EQ(err, where + "19: error: 'rope_offsets_mm' has 3 values for 2 ribs\n");
  std::tie(err, where) = check("motor_total_mm = 320.0", "motor_total_mm = 100.0");
  EXPECT_NE(err.find(": error: torsion-spring release: motor: by settings.t_end_s = 20 s it pays out 100"),
            std::string::npos)
      << err;
  std::tie(err, where) = check("body = \"release_rib\"", "body = \"rocker\"");
  EXPECT_EQ(err, where + "8: error: body 'rocker' does not belong to a torsion_spring mechanism (it has hub, "
                         "release_bay, release_rib, release_spring)\n");
  // the rib's mass from its meshes: a name that is no rib part, densities that do not pair up
  std::tie(err, where) = check("rib_mass_parts = [\"aluminium rib\"]", "rib_mass_parts = [\"alu rib\"]");
  EXPECT_EQ(err, where + "18: error: 'rib_mass_parts': no part 'alu rib' on body release_rib (there are "
                         "'aluminium rib', 'Teflon bush', 'honeycomb rib', 'mesh buttons')\n");
  std::tie(err, where) = check("rib_densities_g_cm3 = [2.7]", "rib_densities_g_cm3 = [2.7, 1.0]");
  EXPECT_EQ(err, where + "23: error: 'rib_densities_g_cm3' needs one density per name in 'rib_mass_parts' (1), got 2\n");
  std::tie(err, where) = check("rib_densities_g_cm3 = [2.7]", "rib_densities_g_cm3 = [-2.7]");
  EXPECT_EQ(err, where + "23: error: 'rib_densities_g_cm3' must be positive, got -2.7\n");
}

// A rib mesh that is not closed cannot give a mass: the scene's numbers are used, with a warning
// naming the line and the mesh, and `check` says where the mass came from.
TEST(CliTest, OpenRibMeshFallsBackToTheScenesMass) {
  const std::filesystem::path dir = ScratchDir("cli_release_open_mesh");
  // one open sheet of two triangles
  WriteText(dir / "sheet.obj", "v 0 -10 -5\nv 200 -10 -5\nv 200 10 -5\nv 0 10 -5\nf 1 2 3\nf 1 3 4\n");
  std::string text = ReadText(std::string(UNFURL_SOURCE_DIR) + "/scenes/two_rib_fixture.toml");
  for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/", at)) {
    text.replace(at, 10, std::string(UNFURL_SOURCE_DIR) + "/assets/");
  }
  const std::string from = std::string(UNFURL_SOURCE_DIR) + "/assets/release_al_rib.glb";
  text.replace(text.find(from), from.size(), (dir / "sheet.obj").string());
  const std::string path = WriteText(dir / "s.toml", text);
  RunResult r = RunUnfurl("check " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.rfind(path + ":" + std::to_string(LineOf(text, "rib_mass_parts")) + ":18: warning: part "
                        "'aluminium rib': ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("not closed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("falls back to rib_mass_kg, rib_cg_mm and rib_inertia_kgmm2"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("rib: m = 214.0 g, centre of mass 120.4 mm"), std::string::npos) << r.out;
  // and with the generated, closed mesh the mass is the mesh's
  r = RunUnfurl("check scenes/two_rib_fixture.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("rib: m = 218.2 g, centre of mass 120.2 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from the meshes of 'aluminium rib' at 2.70 g/cm^3"), std::string::npos) << r.out;
}

TEST(CliTest, DiffExitCodes) {
  const std::filesystem::path dir = ScratchDir("cli_diff");
  Image a(20, 10), b(20, 10), c(20, 11);
  for (std::uint8_t& v : a.rgba) v = 200;
  b = a;
  b.Pixel(5, 5)[2] = 0;
  auto save = [&](const Image& image, const char* name) {
    const std::vector<std::uint8_t> bytes = EncodePng(image);
    WriteText(dir / name, std::string(bytes.begin(), bytes.end()));
    return (dir / name).string();
  };
  const std::string pa = save(a, "a.png"), pb = save(b, "b.png"), pc = save(c, "c.png");
  RunResult r = RunUnfurl("diff " + pa + " " + pa);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("PASS: 0 of 200 pixels", 0), 0u) << r.out;
  r = RunUnfurl("diff " + pa + " " + pb + " --diff-image " + (dir / "d.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out.rfind("FAIL: 1 of 200 pixels (0.5000%)", 0), 0u) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "d.png"));
  r = RunUnfurl("diff " + pa + " " + pb + " --fail-percent 1");
  EXPECT_EQ(r.exit_code, 0);
  r = RunUnfurl("diff " + pa + " " + pc);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, pc + ": error: image is 20x11, " + pa + " is 20x10\n");
  const std::string text = WriteText(dir / "t.png", "not an image");
  r = RunUnfurl("diff " + pa + " " + text);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, text + ": error: not a PNG file\n");
}


// A machine without DejaVu Sans (fontconfig here told to look in no folder) still writes its plots,
// and says once which font the text fell back to; with the font installed nothing is said.
TEST(CliTest, MissingFontIsAWarningNamingTheFallback) {
  const std::filesystem::path dir = ScratchDir("cli_missing_font");
  const std::string conf = WriteText(dir / "fonts.conf",
                                     "<?xml version=\"1.0\"?>\n<fontconfig><cachedir>" + (dir / "cache").string() +
                                         "</cachedir></fontconfig>\n");
  const RunResult bare = RunUnfurl("plot scenes/six_bar_linkage.toml --out " + (dir / "bare").string(),
                                   "FONTCONFIG_FILE=" + conf);
  EXPECT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_NE(bare.err.find("warning: font 'DejaVu Sans' is not installed (Debian: fonts-dejavu-core); "),
            std::string::npos)
      << bare.err;
  // once a process, however many plots drew text
  EXPECT_EQ(bare.err.find("warning: font", bare.err.find("warning: font") + 1), std::string::npos) << bare.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "bare" / "plots" / "fig3_3_displacement.png"));

  const RunResult usual = RunUnfurl("plot scenes/six_bar_linkage.toml --out " + (dir / "usual").string());
  EXPECT_EQ(usual.exit_code, 0) << usual.err;
  EXPECT_EQ(usual.err.find("font"), std::string::npos) << usual.err;
}

// A drive profile with holds: the timeline runs a second either side of the move, the ribs still at
// the ends; an S-curve passes half its travel at half its time and cruises faster than the mean.
TEST(CliTest, DriveProfileWithHoldsShapesTheSolvedMotion) {
  const std::filesystem::path dir = ScratchDir("cli_drive_profile");
  const std::string path = WriteText(
      dir / "s.toml", SceneVariant("t_start_s = 0.0", "profile = \"s_curve\"\naccel_fraction = 0.25\n"
                                                      "hold_stowed_s = 1.0\nhold_deployed_s = 1.0\nt_start_s = 0.0"));
  const RunResult r = RunUnfurl("solve " + path + " --csv " + (dir / "m.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(ReadText(dir / "m.csv"));
  std::string line;
  std::getline(csv, line);  // header: t_s, theta1_deg, ...
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 201u);  // -1 s to 9 s every 0.05 s
  EXPECT_DOUBLE_EQ(rows.front()[0], -1.0);
  EXPECT_DOUBLE_EQ(rows.back()[0], 9.0);
  EXPECT_NEAR(rows[10][1], 0.0, 1e-9);     // t = -0.5 s: held stowed
  EXPECT_NEAR(rows[100][1], 36.0, 1e-6);   // t = 4 s: half of 72 degrees
  EXPECT_NEAR(rows[190][1], 72.0, 1e-6);   // t = 8.5 s: held deployed
  EXPECT_EQ(rows[10][6], 0.0);             // x_dot at rest during the hold
  const RunResult check = RunUnfurl("check " + path);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("drive: theta1 over t -1.00..9.00 s (s_curve over 0.00..8.00 s, held 1.00 s stowed and "
                           "1.00 s deployed)"),
            std::string::npos)
      << check.out;
}

}  // namespace
}  // namespace unfurl
