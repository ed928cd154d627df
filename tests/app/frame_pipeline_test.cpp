// The render/encode pipeline without GL: every frame written as EncodePng encodes it, a bounded
// number of Images however many frames, and a writer's error rethrown on the caller's thread.
#include "app/frame_pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <chrono>

#include "core/error.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / ("frame_pipeline_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::uint8_t> Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// frame i: a picture that differs from every other frame's
void Fill(int i, Image* image) {
  if (image->width != 48) *image = Image(48, 32);
  for (std::size_t k = 0; k < image->rgba.size(); ++k) image->rgba[k] = static_cast<std::uint8_t>(k * 7 + i * 13);
}

std::string Name(int i) { return "frames/f_" + std::to_string(i) + ".png"; }

// the frame whose picture `image` holds (Fill's first byte is 13 i mod 256, distinct for i < 256)
int FrameOf(const Image& image) {
  for (int i = 0; i < 256; ++i) {
    if (static_cast<std::uint8_t>(i * 13) == image.rgba[0]) return i;
  }
  return -1;
}

TEST(FramePipelineTest, WritesEveryFrameAsEncodedWithFewImages) {
  for (const int depth : {0, 1, 2}) {
    const fs::path dir = Scratch("all_" + std::to_string(depth));
    OutputFolder out(dir.string());
    std::vector<std::uint8_t> kept;
    int fresh = 0;  // Images TakeImage made new rather than recycled: the frame buffers allocated
    {
      FramePipeline pipeline(&out, PngOptions{}, depth);
      for (int i = 0; i < 40; ++i) {
        Image image = pipeline.TakeImage();
        if (image.rgba.empty()) {
          ++fresh;
        } else {
          // a recycled Image is handed back only once its frame is written, whole
          const int held = FrameOf(image);
          ASSERT_GE(held, 0) << depth << " " << i;
          EXPECT_LT(held, i) << depth;
          EXPECT_EQ(Slurp(dir / Name(held)), EncodePng(image)) << depth << " frame " << held << " before " << i;
        }
        Fill(i, &image);
        pipeline.Submit(std::move(image), Name(i), i == 7 ? std::vector<std::vector<std::uint8_t>*>{&kept}
                                                          : std::vector<std::vector<std::uint8_t>*>{});
      }
      pipeline.Finish();
    }
    // memory stays flat: 40 frames need at most depth + 2 buffers (one rendering, depth waiting,
    // one encoding), whatever the allocator does with freed ones
    EXPECT_GE(fresh, 1) << depth;
    EXPECT_LE(fresh, depth + 2) << depth;
    ASSERT_EQ(out.entries().size(), 40u);
    for (int i = 0; i < 40; ++i) {
      Image image;
      Fill(i, &image);
      EXPECT_EQ(Slurp(dir / Name(i)), EncodePng(image)) << depth << " " << i;
    }
    Image seventh;
    Fill(7, &seventh);
    EXPECT_EQ(kept, EncodePng(seventh));
  }
}

TEST(FramePipelineTest, TimesAreMeasuredInSeconds) {
  // Times are the second thread's (the caller's, at depth 0) encode and write stages, which run
  // one after the other inside the span from the pipeline's construction to Finish(): so each is
  // positive (each stage ran 40 times; steady_clock counts nanoseconds) and their sum is at most
  // that span. A time never summed stays 0; one in milliseconds, or counted twice, exceeds the span.
  // Only a logical bound: no time limit on how long the work may take.
  for (const int depth : {0, 2}) {
    const fs::path dir = Scratch("times_" + std::to_string(depth));
    OutputFolder out(dir.string());
    const auto start = std::chrono::steady_clock::now();
    FramePipeline pipeline(&out, PngOptions{}, depth);
    for (int i = 0; i < 40; ++i) {
      Image image = pipeline.TakeImage();
      Fill(i, &image);
      pipeline.Submit(std::move(image), Name(i));
    }
    pipeline.Finish();
    const FramePipeline::Times times = pipeline.times();
    const double span_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GT(times.encode_s, 0.0) << depth;
    EXPECT_GT(times.write_s, 0.0) << depth;
    EXPECT_LE(times.encode_s + times.write_s, span_s) << depth;
  }
}

TEST(FramePipelineTest, WriterErrorIsRethrownOnTheCallersThread) {
  for (const int depth : {0, 1, 3}) {
    const fs::path dir = Scratch("error_" + std::to_string(depth));
    OutputFolder out(dir.string());
    std::ofstream(dir / "blocked") << "a file where a folder should be";
    FramePipeline pipeline(&out, PngOptions{}, depth);
    bool thrown = false;
    try {
      for (int i = 0; i < 20; ++i) {
        Image image = pipeline.TakeImage();
        Fill(i, &image);
        // frame 3 cannot be written; the frames after it are not written either
        pipeline.Submit(std::move(image), i == 3 ? "blocked/f_3.png" : Name(i));
      }
      pipeline.Finish();
    } catch (const InputError& e) {
      thrown = true;
      EXPECT_EQ(std::string(e.what()).rfind((dir / "blocked").string() + ": error: cannot create output folder: ", 0), 0u)
          << e.what();
    }
    EXPECT_TRUE(thrown) << depth;
    EXPECT_TRUE(fs::exists(dir / Name(2))) << depth;
    for (int i = 4; i < 20; ++i) EXPECT_FALSE(fs::exists(dir / Name(i))) << depth << " " << i;
  }
}

TEST(FramePipelineTest, DestroyedWithFramesQueuedDoesNotHang) {
  const fs::path dir = Scratch("abandoned");
  OutputFolder out(dir.string());
  {
    FramePipeline pipeline(&out, PngOptions{}, 2);
    for (int i = 0; i < 3; ++i) {
      Image image;
      Fill(i, &image);
      pipeline.Submit(std::move(image), Name(i));
    }
  }
  // whatever was written is whole
  for (int i = 0; i < 3; ++i) {
    if (!fs::exists(dir / Name(i))) continue;
    Image image;
    Fill(i, &image);
    EXPECT_EQ(Slurp(dir / Name(i)), EncodePng(image));
  }
}

}  // namespace
}  // namespace unfurl
