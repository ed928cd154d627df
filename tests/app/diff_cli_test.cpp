// `unfurl diff` as a user runs it: two files or two folders, the summary, --json, --diff-image,
// the HTML report, and every bad input's one-line message with exit 2 and no file left behind.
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

// opaque, every colour channel `value`
Image Flat(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? 255 : value;
  return image;
}

std::string Save(const Image& image, const fs::path& path) {
  fs::create_directories(path.parent_path());
  const std::vector<std::uint8_t> bytes = EncodePng(image);
  return WriteText(path, std::string(bytes.begin(), bytes.end()));
}

TEST(DiffCliTest, SummaryJsonAndDiffImage) {
  const fs::path dir = ScratchDir("diff_cli_summary");
  Image b = Flat(20, 10, 200);
  b.Pixel(7, 3)[1] = 100;
  const std::string pa = Save(Flat(20, 10, 200), dir / "a.png"), pb = Save(b, dir / "b.png");
  RunResult r = RunUnfurl("diff " + pa + " " + pb + " --diff-image " + (dir / "d.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "FAIL: 1 of 200 pixels (0.5000%) differ by more than 0.0039; max 0.3922 at (7, 3), mean 0.001961\n");
  const Image d = ReadPng((dir / "d.png").string());
  EXPECT_EQ(d.Pixel(7, 3)[0], 255);
  EXPECT_EQ(d.Pixel(7, 3)[1], 0);
  // one failure allowed: it passes, and the difference is still reported as a warning (--warn's
  // default, as idiff's, is any difference)
  r = RunUnfurl("diff " + pa + " " + pb + " --json --allow-failures 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"result\": \"warn\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"failing_pixels\": 1, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"worst_x\": 7, \"worst_y\": 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"allow_failures\": 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"hard_fail\": null"), std::string::npos) << r.out;
  // warnings: exit 0, said
  r = RunUnfurl("diff " + pa + " " + pb + " --fail 0.5");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("WARN: 0 of 200 pixels", 0), 0u) << r.out;
  r = RunUnfurl("diff " + pa + " " + pb + " --fail 0.5 --hard-warn 0 --warn 0 --json");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\"result\": \"warn\""), std::string::npos) << r.out;
  // perceptual: a 100-level change of green alone is far beyond 0.1
  r = RunUnfurl("diff " + pa + " " + pb + " --perceptual --threshold 0.1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("differ perceptually (YIQ threshold 0.100)"), std::string::npos) << r.out;
}

TEST(DiffCliTest, BadOptionsAreOneLineExit2) {
  const fs::path dir = ScratchDir("diff_cli_options");
  const std::string pa = Save(Flat(4, 4, 9), dir / "a.png");
  const std::pair<std::string, std::string> cases[] = {
      {"--fail -0.1", "error: --fail: must be in 0..1, got -0.1\n"},
      {"--fail 1.5", "error: --fail: must be in 0..1, got 1.5\n"},
      {"--fail nan", "error: --fail: expected a number, got 'nan'\n"},
      {"--fail-percent 101", "error: --fail-percent: must be in 0..100, got 101\n"},
      {"--warn-percent -1", "error: --warn-percent: must be in 0..100, got -1\n"},
      {"--hard-fail inf", "error: --hard-fail: expected a number, got 'inf'\n"},
      {"--allow-failures 1.5", "error: --allow-failures: expected a whole number, got '1.5'\n"},
      {"--threshold 0.2", "error: --threshold: applies to --perceptual only (the numeric test's threshold is --fail)\n"},
      {"--perceptual --threshold 2", "error: --threshold: must be in 0..1, got 2\n"},
      {"--alpha over", "error: --alpha: expected channel or premultiplied, got 'over'\n"},
      {"--fial 0.1", "error: unknown option '--fial' for 'unfurl diff'; did you mean '--fail'?\n"},
  };
  for (const auto& [options, message] : cases) {
    const RunResult r = RunUnfurl("diff " + pa + " " + pa + " " + options + " --diff-image " + (dir / "d.png").string());
    EXPECT_EQ(r.exit_code, 2) << options;
    EXPECT_EQ(r.err, message) << options;
    EXPECT_TRUE(r.out.empty()) << options;
  }
  EXPECT_FALSE(fs::exists(dir / "d.png"));
  const RunResult one = RunUnfurl("diff " + pa);
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_EQ(one.err, "error: 'unfurl diff' needs two PNG files or two folders, got 1\n");
}

TEST(DiffCliTest, UnreadableFilesAreNamedAndLeaveNoDiffImage) {
  const fs::path dir = ScratchDir("diff_cli_bad_files");
  const std::string pa = Save(Flat(16, 16, 9), dir / "a.png");
  const std::string text = WriteText(dir / "text.png", "not an image");
  std::vector<std::uint8_t> bytes = EncodePng(Flat(16, 16, 9));
  bytes.resize(bytes.size() / 2);
  const std::string half = WriteText(dir / "half.png", std::string(bytes.begin(), bytes.end()));
  const std::string big = Save(Flat(16, 17, 9), dir / "big.png");
  const fs::path d = dir / "d.png";
  RunResult r = RunUnfurl("diff " + pa + " " + text + " --diff-image " + d.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, text + ": error: not a PNG file\n");
  r = RunUnfurl("diff " + half + " " + pa + " --diff-image " + d.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(half + ": error: corrupt PNG: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  r = RunUnfurl("diff " + pa + " " + big + " --diff-image " + d.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, big + ": error: image is 16x17, " + pa + " is 16x16\n");
  r = RunUnfurl("diff " + pa + " " + (dir / "none.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "none.png").string() + ": error: cannot open image: No such file or directory\n");
  EXPECT_FALSE(fs::exists(d));
  // a diff image into a folder that does not exist: bad input, nothing written
  r = RunUnfurl("diff " + pa + " " + pa + " --diff-image " + (dir / "no" / "d.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "no" / "d.png").string()), std::string::npos) << r.err;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST(DiffCliTest, FoldersMissingExtraAndAReport) {
  const fs::path dir = ScratchDir("diff_cli_folders");
  const fs::path a = dir / "a", b = dir / "b", report = dir / "report";
  Image changed = Flat(8, 8, 50);
  changed.Pixel(1, 2)[0] = 250;
  Save(Flat(8, 8, 50), a / "same.png");
  Save(Flat(8, 8, 50), b / "same.png");
  Save(Flat(8, 8, 50), a / "sub" / "changed.png");
  Save(changed, b / "sub" / "changed.png");
  Save(Flat(8, 8, 50), a / "only_a.png");
  Save(Flat(8, 8, 50), b / "<b>&'x\".png");  // a name HTML must escape
  Save(Flat(8, 9, 50), a / "size.png");
  Save(Flat(8, 8, 50), b / "size.png");
  WriteText(a / "notes.txt", "not a picture, not compared");
  const RunResult r = RunUnfurl("diff " + a.string() + " " + b.string() + " --report " + report.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("EXTRA <b>&'x\".png: only in " + (b / "<b>&'x\".png").string() + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MISSING only_a.png: only in " + (a / "only_a.png").string() + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL size.png: sizes differ: 8x9 and 8x8\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL sub/changed.png: 1 of 64 pixels"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("same.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL: 5 images compared, 4 failing; report " + (report / "index.html").string()), std::string::npos)
      << r.out;
  const std::string html = ReadText(report / "index.html");
  EXPECT_NE(html.find("&lt;b&gt;&amp;&#39;x&quot;.png"), std::string::npos);
  EXPECT_EQ(html.find("<b>&'x"), std::string::npos);
  EXPECT_NE(html.find("sub/changed.png"), std::string::npos);
  // the failing pair side by side with its diff picture, copied into the report
  for (const char* f : {"a", "b", "diff"}) {
    const fs::path copy = report / "images" / (std::string("0004_") + f + ".png");  // sub/changed.png is entry 4
    EXPECT_TRUE(fs::exists(copy)) << copy;
    EXPECT_NE(html.find("images/0004_" + std::string(f) + ".png"), std::string::npos) << f;
  }
  EXPECT_EQ(ReadPng((report / "images" / "0004_b.png").string()).Pixel(1, 2)[0], 250);
  // the same folders against themselves: pass, and a report that says so, with no stale images
  const RunResult same = RunUnfurl("diff " + a.string() + " " + a.string() + " --report " + report.string() + " --json");
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("\"result\": \"pass\""), std::string::npos) << same.out;
  EXPECT_NE(same.out.find("\"name\": \"sub/changed.png\""), std::string::npos) << same.out;
  EXPECT_TRUE(fs::is_empty(report / "images"));
  EXPECT_NE(ReadText(report / "index.html").find("4 images: 0 failing"), std::string::npos);
}

TEST(DiffCliTest, FolderErrors) {
  const fs::path dir = ScratchDir("diff_cli_folder_errors");
  const fs::path full = dir / "full", empty = dir / "empty";
  const std::string file = Save(Flat(4, 4, 1), full / "x.png");
  fs::create_directories(empty);
  WriteText(empty / "readme.txt", "no pictures here");
  RunResult r = RunUnfurl("diff " + full.string() + " " + empty.string() + " --report " + (dir / "r").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, empty.string() + ": error: no PNG files in this folder\n");
  EXPECT_FALSE(fs::exists(dir / "r"));
  r = RunUnfurl("diff " + full.string() + " " + file);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file + ": error: not a folder, while " + full.string() + " is one; compare two files or two folders\n");
  r = RunUnfurl("diff " + full.string() + " " + full.string() + " --diff-image " + (dir / "d.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --diff-image is for two files; with folders the diff pictures go in the --report folder\n");
  // an unreadable PNG in a folder is named
  const fs::path other = dir / "other";
  fs::create_directories(other);
  WriteText(other / "x.png", "garbage");
  r = RunUnfurl("diff " + full.string() + " " + other.string() + " --report " + (dir / "r").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (other / "x.png").string() + ": error: not a PNG file\n");
}

}  // namespace
}  // namespace unfurl
