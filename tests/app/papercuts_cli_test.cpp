// Papercuts a new user hit (issue 14, items 16-18), run through build/unfurl: bare `unfurl`, the
// --video message, counts in the singular, folder `diff` with no report unasked and a corrupt PNG
// reported as its pair's error, plot CSV column names, and the docs' example scene with an STL.
// None of these needs a GL context.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "app/run_unfurl.h"
#include "image/png.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// `unfurl ARGS` run in the folder `cwd` (RunUnfurl runs in the source folder): its exit code and
// stdout, stderr kept in cwd/err.txt
RunResult RunIn(const fs::path& cwd, const std::string& args) {
  const std::string command = "cd '" + cwd.string() + "' && '" UNFURL_BINARY_DIR "/unfurl' " + args +
                              " >out.txt 2>err.txt";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = ReadText(cwd / "out.txt");
  r.err = ReadText(cwd / "err.txt");
  fs::remove(cwd / "out.txt");
  fs::remove(cwd / "err.txt");
  return r;
}

// the names in a folder, sorted
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(PapercutsCliTest, BareUnfurlIsUsageOnStderrAndExit2) {
  RunResult r = RunUnfurl("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("unfurl ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("usage:\n  unfurl render [SCENE]"), std::string::npos) << r.err;
  // asked for, the usage is the answer: stdout and 0, the same text
  const RunResult help = RunUnfurl("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.err, "");
  EXPECT_EQ(help.out, r.err);
}

TEST(PapercutsCliTest, VideoMessagesListEveryAcceptedValue) {
  const fs::path dir = ScratchDir("papercuts_video");
  RunResult r = RunUnfurl("render scenes/six_bar_linkage.toml --video avi --out " + (dir / "r").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --video: expected mp4, gif or none, got 'avi'\n");
  EXPECT_FALSE(fs::exists(dir / "r"));
  // assemble checks it before it writes a file (a folder that is no render is named after it)
  r = RunUnfurl("assemble " + dir.string() + " --out " + (dir / "a").string() + " --video avi");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --video: expected mp4, gif or none, got 'avi'\n");
  EXPECT_FALSE(fs::exists(dir / "a"));
  // the scene key's message lists them too
  const std::string scene = WriteText(dir / "s.toml", "[render]\nvideo = \"avi\"\n");
  r = RunUnfurl("check " + scene);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, scene + ":2:9: error: 'video' must be 'mp4', 'gif' or 'none', got 'avi'\n");
}

TEST(PapercutsCliTest, OneIsSingular) {
  // six_bar_linkage has one rib
  RunResult r = RunUnfurl("check scenes/six_bar_linkage.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("scenes/six_bar_linkage.toml: ok: 1 rib, 12 parts (", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(" triangles drawn), 2 views\n"), std::string::npos) << r.out;
  // one part, one view
  const fs::path dir = ScratchDir("papercuts_singular");
  const std::string scene = WriteText(dir / "one.toml", "[layout]\nribs = 1\n[[part]]\nname = \"hub\"\nfile = \"" +
                                                            std::string(UNFURL_SOURCE_DIR) + "/assets/hub.glb\"\nbody = \"hub\"\n");
  r = RunUnfurl("check " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": ok: 1 rib, 1 part ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("drawn), 1 view\n"), std::string::npos) << r.out;
  // a torsion-spring scene of one rib given two rope offsets
  const std::string release = WriteText(dir / "release.toml", "[mechanism]\ntype = \"torsion_spring\"\n[layout]\n"
                                                              "ribs = 1\n[release]\nrope_offsets_mm = [0.0, 1.0]\n");
  r = RunUnfurl("check " + release);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, release + ":6:19: error: 'rope_offsets_mm' has 2 values for 1 rib\n");
  // one image in each folder
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  const std::vector<std::uint8_t> png = EncodePng(Image(2, 2));
  WriteText(dir / "a" / "x.png", std::string(png.begin(), png.end()));
  WriteText(dir / "b" / "x.png", std::string(png.begin(), png.end()));
  r = RunIn(dir, "diff a b");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "PASS: 1 image compared, 0 failing\n");
}

// opaque, every colour channel `value`
Image Flat(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? 255 : value;
  return image;
}

void Save(const Image& image, const fs::path& path) {
  fs::create_directories(path.parent_path());
  const std::vector<std::uint8_t> bytes = EncodePng(image);
  WriteText(path, std::string(bytes.begin(), bytes.end()));
}

TEST(PapercutsCliTest, FolderDiffWritesNoReportUnasked) {
  const fs::path dir = ScratchDir("papercuts_diff_no_report");
  Image changed = Flat(8, 8, 50);
  changed.Pixel(3, 3)[0] = 200;
  Save(Flat(8, 8, 50), dir / "a" / "x.png");
  Save(changed, dir / "b" / "x.png");
  const RunResult r = RunIn(dir, "diff a b");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "FAIL x.png: 1 of 64 pixels (1.5625%) differ by more than 0.0039; max 0.5882 at (3, 3), mean 0.009191\n"
                   "FAIL: 1 image compared, 1 failing\n");
  // the working folder holds what it held: no diff_report/ written unasked
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a", "b"}));
}

// One corrupt PNG among several: that pair's error on stderr, in the summary, the JSON and the
// report; every other pair still compared (a real difference found), and exit 2 over 1.
TEST(PapercutsCliTest, FolderDiffReportsAnUnreadablePngAsItsPairsError) {
  const fs::path dir = ScratchDir("papercuts_diff_corrupt");
  const fs::path a = dir / "a", b = dir / "b", report = dir / "report";
  Image changed = Flat(8, 8, 50);
  changed.Pixel(1, 2)[0] = 250;
  Save(Flat(8, 8, 50), a / "1_same.png");
  Save(Flat(8, 8, 50), b / "1_same.png");
  Save(Flat(8, 8, 50), a / "2_bad.png");
  std::vector<std::uint8_t> half = EncodePng(Flat(8, 8, 50));
  half.resize(half.size() / 2);
  WriteText(b / "2_bad.png", std::string(half.begin(), half.end()));
  Save(Flat(8, 8, 50), a / "3_changed.png");
  Save(changed, b / "3_changed.png");
  WriteText(b / "4_text.png", "not a picture");  // in B only, and unreadable
  const std::string bad = (b / "2_bad.png").string(), text = (b / "4_text.png").string();
  const std::string folders = a.string() + " " + b.string() + " --report " + report.string();
  RunResult r = RunUnfurl("diff " + folders);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // each unreadable file: one line on stderr, as a lone unreadable file gets
  EXPECT_EQ(r.err, bad + ": error: corrupt PNG: file is truncated\n" + text + ": error: not a PNG file\n");
  EXPECT_EQ(r.out, "ERROR 2_bad.png: " + bad + ": corrupt PNG: file is truncated\n"
                   "FAIL 3_changed.png: 1 of 64 pixels (1.5625%) differ by more than 0.0039; max 0.7843 at (1, 2), "
                   "mean 0.012255\n"
                   "ERROR 4_text.png: only in " + text + ", and " + text + ": not a PNG file\n"
                   "ERROR: 4 images compared, 3 failing (2 unreadable); report " + (report / "index.html").string() + "\n");
  const std::string html = ReadText(report / "index.html");
  EXPECT_NE(html.find("<p class=\"error\">4 images: 3 failing, 0 with warnings, 2 unreadable</p>"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<td class=\"error\">error</td><td>ERROR 2_bad.png: " + bad + ": corrupt PNG: file is truncated</td>"),
            std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"fail\">fail</td><td>FAIL 3_changed.png: 1 of 64 pixels"), std::string::npos) << html;
  // the readable image of the broken pair is shown; the changed pair with its diff picture
  EXPECT_TRUE(fs::exists(report / "images" / "0001_a.png"));
  EXPECT_FALSE(fs::exists(report / "images" / "0001_b.png"));
  EXPECT_TRUE(fs::exists(report / "images" / "0002_diff.png"));
  r = RunUnfurl("diff " + folders + " --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.out.find("\"result\": \"error\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"2_bad.png\", \"status\": \"error\", \"kind\": \"unreadable\", \"a\": \"" +
                       (a / "2_bad.png").string() + "\", \"b\": \"" + bad + "\", \"note\": \"" + bad +
                       ": corrupt PNG: file is truncated\"}"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"3_changed.png\", \"status\": \"fail\", \"kind\": \"compared\""), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"1_same.png\", \"status\": \"pass\""), std::string::npos) << r.out;
}

// data/<plot>.csv of every scene: one header line of ASCII quantity-and-unit names, as `solve`
// names its columns (t_s, x_mm, theta0_deg, crank_torque_Nmm), none twice in a file.
TEST(PapercutsCliTest, PlotCsvColumnsAreAsciiQuantityAndUnitNames) {
  const std::regex header("[A-Za-z][A-Za-z0-9_]*(,[A-Za-z][A-Za-z0-9_]*)*");
  int files = 0;
  for (const fs::directory_entry& scene : fs::directory_iterator(fs::path(UNFURL_SOURCE_DIR) / "scenes")) {
    if (scene.path().extension() != ".toml") continue;
    const std::string name = scene.path().stem().string();
    const fs::path dir = ScratchDir("papercuts_plot_" + name);
    const RunResult r = RunUnfurl("plot " + scene.path().string() + " --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    for (const fs::directory_entry& csv : fs::directory_iterator(dir / "data")) {
      std::istringstream in(ReadText(csv.path()));
      std::string first;
      std::getline(in, first);
      EXPECT_TRUE(std::regex_match(first, header)) << csv.path() << ": " << first;
      std::set<std::string> seen;
      std::istringstream fields(first);
      for (std::string field; std::getline(fields, field, ',');) {
        EXPECT_TRUE(seen.insert(field).second) << csv.path() << ": '" << field << "' twice";
      }
      // the rest is data (numbers, a diagram's point labels): no second header
      for (std::string line; std::getline(in, line);) {
        EXPECT_FALSE(std::regex_match(line, header)) << csv.path() << ": " << line;
      }
      ++files;
    }
  }
  EXPECT_GE(files, 40);
  // the quantities by name, as solve writes them
  const fs::path six = ScratchDir("papercuts_plot_six_bar");
  ASSERT_EQ(RunUnfurl("plot scenes/six_bar.toml --out " + six.string()).exit_code, 0);
  const std::pair<const char*, const char*> expected[] = {
      {"fig3_3_displacement", "x_mm,theta0_deg"},
      {"a3_velocity", "x_dot_mm_s,theta0_dot_deg_s"},
      {"a3_acceleration", "x_ddot_mm_s2,theta0_ddot_deg_s2"},
      {"a3_x_acceleration", "t_s,x_ddot_mm_s2"},
      {"a3_theta0_acceleration", "t_s,theta0_ddot_deg_s2"},
      {"a3_link_lengths", "theta1_deg,L6_mm,L4_mm,L1_mm,L5_mm,L2_mm,L0_mm"},
      {"fig3_12_torque", "theta1_deg,crank_torque_Nmm"},
      {"rope_speed", "t_s,rope_speed_mm_s"},
  };
  for (const auto& [plot, columns] : expected) {
    const std::string csv = ReadText(six / "data" / (std::string(plot) + ".csv"));
    EXPECT_EQ(csv.substr(0, csv.find('\n')), columns) << plot;
  }
  const fs::path release = ScratchDir("papercuts_plot_two_rib_fixture");
  ASSERT_EQ(RunUnfurl("plot scenes/two_rib_fixture.toml --out " + release.string()).exit_code, 0);
  const std::string tension = ReadText(release / "data" / "release_tension.csv");
  EXPECT_EQ(tension.substr(0, tension.find('\n')), "t_s,rope0_N,rope1_N");
}

// docs/examples/own_stl.toml, the README's complete scene with a part of the user's own (an ASCII
// STL beside it): `check` accepts it and counts its parts.
TEST(PapercutsCliTest, ExampleSceneWithAnStlChecks) {
  const RunResult r = RunUnfurl("check docs/examples/own_stl.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("docs/examples/own_stl.toml: ok: 8 ribs, 4 parts (", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("rocker (rib) 103.32 -> 179.43 deg"), std::string::npos) << r.out;
  // the STL is a closed 12-triangle paddle: 8 ribs of it drawn
  EXPECT_NE(ReadText(fs::path(UNFURL_SOURCE_DIR) / "docs/examples/paddle_rib.stl").find("solid paddle"), std::string::npos);
}

// The README's `check` example is what `check` prints today, line for line.
TEST(PapercutsCliTest, ReadmeCheckExampleIsCurrent) {
  const std::string readme = ReadText(fs::path(UNFURL_SOURCE_DIR) / "README.md");
  const std::string command = "build/unfurl check scenes/six_bar.toml\n";
  const std::size_t at = readme.find(command);
  ASSERT_NE(at, std::string::npos);
  std::istringstream lines(readme.substr(at + command.size()));
  std::string example;
  for (std::string line; std::getline(lines, line) && line.rfind("#   ", 0) == 0;) example += line.substr(4) + "\n";
  const RunResult r = RunUnfurl("check scenes/six_bar.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(example, r.out);
}

}  // namespace
}  // namespace unfurl
