// render --compare GOLDEN_DIR: a changed link length fails and the report names its figures; the
// original scene passes; --update-golden, alternates (name_1.png), orphans and golden.json.
#include <gtest/gtest.h>

#include <filesystem>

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

// the golden suite's render and tolerances (tests/golden/CMakeLists.txt says why these)
const char kSuiteRender[] = " --size 360x200 --frames 0:1 --video none --quiet ";
const char kSuiteTolerance[] = " --fail 0.1 --fail-percent 0.3 ";

// a scene copied into dir, its "../assets" paths made absolute, with `from` replaced by `to`
std::string CopyScene(const std::string& scene, const fs::path& dir, const std::string& from = "",
                      const std::string& to = "") {
  std::string text = ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes" / (scene + ".toml"));
  for (std::size_t at = text.find("\"../"); at != std::string::npos; at = text.find("\"../", at)) {
    text.replace(at + 1, 2, UNFURL_SOURCE_DIR "/scenes/..");
  }
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  fs::create_directories(dir);
  return WriteText(dir / (scene + ".toml"), text);
}

TEST(GoldenTest, ChangedLinkLengthFailsNamingItsFiguresAndTheOriginalPasses) {
  const fs::path dir = ScratchDir("golden_link_length");
  const std::string golden = UNFURL_SOURCE_DIR "/tests/golden/six_bar";
  // the rocker L5 10 mm longer: every rib sits at another angle
  const std::string changed = CopyScene("six_bar", dir / "changed", "L5_mm = 150.0", "L5_mm = 160.0");
  const fs::path out = dir / "out_changed";
  RunResult r = RunUnfurl("render " + changed + " --out " + out.string() + kSuiteRender + "--compare " + golden +
                          kSuiteTolerance);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string html = ReadText(out / "compare" / "index.html");
  for (const char* figure : {"fig3_6_deployed.png", "deployed_iso.png", "half_iso.png"}) {
    EXPECT_NE(r.out.find(std::string("compare: FAIL ") + figure), std::string::npos) << figure << "\n" << r.out;
    EXPECT_NE(html.find(std::string(figure) + "</h2>"), std::string::npos) << figure;
  }
  EXPECT_NE(r.out.find("failing; report " + (out / "compare" / "index.html").string()), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "compare" / "images" / "0000_diff.png"));
  // the original scene, copied the same way, passes
  const std::string original = CopyScene("six_bar", dir / "original");
  r = RunUnfurl("render " + original + " --out " + (dir / "out_original").string() + kSuiteRender + "--compare " +
                golden + kSuiteTolerance);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "");  // --quiet, as the suite runs it: nothing said when every figure passes
}

TEST(GoldenTest, UpdateGoldenAlternatesOrphansAndTheRecord) {
  const fs::path dir = ScratchDir("golden_update");
  const fs::path golden = dir / "golden", out = dir / "out";
  const std::string render = "render scenes/six_bar_linkage.toml --size 64x48 --frames 0:1 --video none --out " +
                             out.string() + " --compare " + golden.string();
  RunResult r = RunUnfurl(render);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, golden.string() + ": error: no such folder of reference images (--update-golden creates it)\n");
  EXPECT_FALSE(fs::exists(out));

  r = RunUnfurl(render + " --update-golden");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("golden: wrote " + (golden / "stowed_iso.png").string()), std::string::npos) << r.out;
  const std::string record = ReadText(golden / "golden.json");
  EXPECT_NE(record.find("{\"path\": \"stowed_iso.png\", \"unfurl\": \""), std::string::npos) << record;
  EXPECT_NE(record.find("\"renderer\": \"llvmpipe"), std::string::npos) << record;
  EXPECT_NE(record.find("\"size\": \"64x48\""), std::string::npos) << record;
  // the references hold the same pixels as the figures
  EXPECT_EQ(ReadPng((golden / "half_side.png").string()).rgba, ReadPng((out / "figures" / "half_side.png").string()).rgba);

  r = RunUnfurl(render);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(ReadText(out / "compare" / "index.html").find(" 0 failing"), std::string::npos);
  // one view: the other view's references are not blamed for having no figure
  r = RunUnfurl(render + " --view side");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("compare: 3 figures against "), std::string::npos) << r.out;

  // a wrong reference fails; the right picture as an alternate (name_1.png) passes
  fs::copy_file(golden / "deployed_iso.png", golden / "stowed_iso.png", fs::copy_options::overwrite_existing);
  r = RunUnfurl(render);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("compare: FAIL stowed_iso.png: "), std::string::npos) << r.out;
  fs::copy_file(out / "figures" / "stowed_iso.png", golden / "stowed_iso_1.png");
  r = RunUnfurl(render);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;

  // a reference no figure claims fails, and --update-golden removes it
  fs::copy_file(golden / "half_iso.png", golden / "gone.png");
  r = RunUnfurl(render);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("compare: MISSING gone.png: only in " + (golden / "gone.png").string()), std::string::npos) << r.out;
  r = RunUnfurl(render + " --update-golden");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(golden / "gone.png"));
  EXPECT_TRUE(fs::exists(golden / "stowed_iso_1.png"));  // it passed: left alone

  // --add-alternate writes a failing figure as the next name_N.png, the others untouched
  fs::remove(golden / "stowed_iso_1.png");
  const std::string wrong = ReadText(golden / "stowed_iso.png");
  r = RunUnfurl(render + " --update-golden --add-alternate");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadText(golden / "stowed_iso.png"), wrong);
  EXPECT_TRUE(fs::exists(golden / "stowed_iso_1.png"));
  EXPECT_NE(ReadText(golden / "golden.json").find("\"path\": \"stowed_iso_1.png\""), std::string::npos);
  EXPECT_EQ(RunUnfurl(render).exit_code, 0);
}

TEST(GoldenTest, CompareOptionsAreChecked) {
  const fs::path dir = ScratchDir("golden_options");
  RunResult r = RunUnfurl("render scenes/six_bar_linkage.toml --fail 0.1 --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: '--fail' applies to --compare GOLDEN_DIR only (unfurl render --help)\n");
  r = RunUnfurl("render scenes/six_bar_linkage.toml --compare " + dir.string() + " --fail-percent 200 --out " +
                (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --fail-percent: must be in 0..100, got 200\n");
  r = RunUnfurl("render scenes/six_bar_linkage.toml --compare " + dir.string() + " --add-alternate --out " +
                (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --add-alternate: goes with --update-golden\n");
  EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace
}  // namespace unfurl
