// `unfurl diff` and OpenImageIO's idiff agree on pass / warn / fail for the same options, on images
// made here: one pixel changed by a known amount, an anti-aliased edge shifted by a pixel, a changed
// alpha, colour changes below and above each threshold. Skipped where idiff is not installed
// (Debian: openimageio-tools, which tools/setup-debian.sh installs), a failure where CI is set.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/run_unfurl.h"
#include "image/png.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

Image Flat(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? 255 : value;
  return image;
}

Image WithPixel(Image image, int x, int y, int channel, std::uint8_t value) {
  image.Pixel(x, y)[channel] = value;
  return image;
}

// a vertical edge: black, one grey (anti-aliased) column, white
Image Edge(int aa_column) {
  Image image = Flat(12, 6, 0);
  for (int y = 0; y < 6; ++y) {
    for (int x = aa_column; x < 12; ++x) {
      for (int c = 0; c < 3; ++c) image.Pixel(x, y)[c] = x == aa_column ? 128 : 255;
    }
  }
  return image;
}

struct Case {
  const char* what;
  Image a, b;
  std::string unfurl_options, idiff_options;
};

enum class Verdict { kPass, kWarn, kFail, kError };

const char* Name(Verdict v) {
  return v == Verdict::kPass ? "pass" : v == Verdict::kWarn ? "warn" : v == Verdict::kFail ? "fail" : "error";
}

TEST(DiffIdiffAgreementTest, SameVerdictForTheSameOptions) {
  UNFURL_REQUIRE_TOOL("idiff", "openimageio-tools");
  const fs::path dir = ScratchDir("diff_idiff");
  const Image grey = Flat(10, 10, 100);
  const Image plus10 = WithPixel(grey, 3, 4, 0, 110);   // one pixel, red + 10 levels (0.039)
  const Image plus20 = WithPixel(grey, 5, 5, 1, 120);   // green + 20 levels (0.078)
  const Image plus30 = WithPixel(grey, 5, 5, 1, 130);   // green + 30 levels (0.118)
  const Image alpha200 = WithPixel(grey, 2, 7, 3, 200);  // alpha 255 -> 200 (0.216)
  Image clear = Flat(4, 4, 0), half = Flat(4, 4, 200);
  for (std::size_t i = 3; i < clear.rgba.size(); i += 4) clear.rgba[i] = 0, half.rgba[i] = 128;
  const Image clear_red = WithPixel(clear, 1, 1, 0, 255);
  Image half_dimmer = half;
  for (int c = 0; c < 3; ++c) half_dimmer.Pixel(2, 2)[c] = 100;
  std::vector<Case> cases = {
      {"one pixel +10, default options (idiff: any difference fails; unfurl: more than 1/255)", grey, plus10, "", ""},
      {"one pixel +10, fail 0.03", grey, plus10, "--fail 0.03", "-fail 0.03"},
      {"one pixel +10, fail 0.05", grey, plus10, "--fail 0.05", "-fail 0.05"},
      {"one pixel +10, fail 0.03, 1% allowed (1 of 100 is not more)", grey, plus10, "--fail 0.03 --fail-percent 1",
       "-fail 0.03 -failpercent 1"},
      {"one pixel +10, fail 0.03, 0.5% allowed", grey, plus10, "--fail 0.03 --fail-percent 0.5",
       "-fail 0.03 -failpercent 0.5"},
      {"one pixel +10, fail 0.03, 1 failure allowed", grey, plus10, "--fail 0.03 --allow-failures 1",
       "-fail 0.03 -allowfailures 1"},
      {"one pixel +10, 50% allowed, hard fail 0.03", grey, plus10, "--fail 0.03 --fail-percent 50 --hard-fail 0.03",
       "-fail 0.03 -failpercent 50 -hardfail 0.03"},
      {"one pixel +10, 50% allowed, hard fail 0.05", grey, plus10, "--fail 0.03 --fail-percent 50 --hard-fail 0.05",
       "-fail 0.03 -failpercent 50 -hardfail 0.05"},
      {"edge shifted a pixel, 10% allowed (12 of 72 fail)", Edge(5), Edge(6), "--fail 0.1 --fail-percent 10",
       "-fail 0.1 -failpercent 10"},
      {"edge shifted a pixel, 20% allowed", Edge(5), Edge(6), "--fail 0.1 --fail-percent 20", "-fail 0.1 -failpercent 20"},
      {"edge shifted a pixel, fail 0.6 (max 0.502)", Edge(5), Edge(6), "--fail 0.6", "-fail 0.6"},
      {"alpha -55 levels, fail 0.2", grey, alpha200, "--fail 0.2", "-fail 0.2"},
      {"alpha -55 levels, fail 0.25", grey, alpha200, "--fail 0.25", "-fail 0.25"},
      {"transparent pixels of different colours: the same once premultiplied", clear, clear_red, "", ""},
      {"half-transparent colour 200 -> 100 (0.197 premultiplied), fail 0.15", half, half_dimmer, "--fail 0.15",
       "-fail 0.15"},
      {"half-transparent colour 200 -> 100 (0.197 premultiplied), fail 0.25", half, half_dimmer, "--fail 0.25",
       "-fail 0.25"},
      {"green +20, fail 0.1: below", grey, plus20, "--fail 0.1", "-fail 0.1"},
      {"green +30, fail 0.1: above", grey, plus30, "--fail 0.1", "-fail 0.1"},
      {"green +20, fail 0.1, warn 0.05: a warning", grey, plus20, "--fail 0.1 --warn 0.05", "-fail 0.1 -warn 0.05"},
      {"green +20, fail 0.1, warn 0.1: nothing", grey, plus20, "--fail 0.1 --warn 0.1", "-fail 0.1 -warn 0.1"},
      {"green +20, warn 0.05, 1% of warnings allowed", grey, plus20, "--fail 0.1 --warn 0.05 --warn-percent 1",
       "-fail 0.1 -warn 0.05 -warnpercent 1"},
      {"green +20, hard warn 0.05", grey, plus20, "--fail 0.1 --warn 0.1 --hard-warn 0.05",
       "-fail 0.1 -warn 0.1 -hardwarn 0.05"},
  };
  int agreed = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::vector<std::uint8_t> pa = EncodePng(c.a), pb = EncodePng(c.b);
    const std::string a = WriteText(dir / ("a" + std::to_string(i) + ".png"), std::string(pa.begin(), pa.end()));
    const std::string b = WriteText(dir / ("b" + std::to_string(i) + ".png"), std::string(pb.begin(), pb.end()));
    const RunResult ours = RunUnfurl("diff " + a + " " + b + " " + c.unfurl_options);
    Verdict our = ours.exit_code == 1 ? Verdict::kFail
                        : ours.exit_code != 0 ? Verdict::kError
                        : ours.out.rfind("WARN", 0) == 0 ? Verdict::kWarn
                                                         : Verdict::kPass;
    const int status = std::system(("idiff -q " + c.idiff_options + " " + a + " " + b + " >/dev/null 2>&1").c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // idiff: 0 match, 1 warning, 2 failure, 3 different sizes, 4 file error
    Verdict theirs = code == 0 ? Verdict::kPass : code == 1 ? Verdict::kWarn : code == 2 ? Verdict::kFail : Verdict::kError;
    // the exit status class: warnings exit 0 in both (idiff 2.4 reports none, exit 0 and "PASS",
    // where unfurl says WARN; later idiffs exit 1 "WARNING"), so warn and pass are one class
    auto cls = [](Verdict v) { return v == Verdict::kWarn ? Verdict::kPass : v; };
    our = cls(our), theirs = cls(theirs);
    EXPECT_EQ(Name(our), std::string(Name(theirs))) << c.what << "\n  unfurl diff " << c.unfurl_options << ": " << ours.out
                                                    << ours.err;
    agreed += our == theirs ? 1 : 0;
  }
  EXPECT_EQ(agreed, static_cast<int>(cases.size()));
}

}  // namespace
}  // namespace unfurl
