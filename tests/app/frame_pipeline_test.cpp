// The render/encode pipeline without GL: every frame written as EncodePng encodes it, a bounded
// number of Images however many frames, and a writer's error rethrown on the caller's thread.
#include "app/frame_pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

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

TEST(FramePipelineTest, WritesEveryFrameAsEncodedWithFewImages) {
  for (const int depth : {0, 1, 2}) {
    const fs::path dir = Scratch("all_" + std::to_string(depth));
    OutputFolder out(dir.string());
    std::vector<std::uint8_t> kept;
    std::set<const std::uint8_t*> buffers;
    {
      FramePipeline pipeline(&out, PngOptions{}, depth);
      for (int i = 0; i < 40; ++i) {
        Image image = pipeline.TakeImage();
        Fill(i, &image);
        buffers.insert(image.rgba.data());
        pipeline.Submit(std::move(image), Name(i), i == 7 ? std::vector<std::vector<std::uint8_t>*>{&kept}
                                                          : std::vector<std::vector<std::uint8_t>*>{});
      }
      pipeline.Finish();
      EXPECT_GE(pipeline.times().encode_s, 0.0);
    }
    // memory stays flat: the Images are recycled, at most depth + 2 of them
    EXPECT_LE(buffers.size(), static_cast<std::size_t>(depth + 2)) << depth;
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
