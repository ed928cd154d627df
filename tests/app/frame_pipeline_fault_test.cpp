// The render/encode pipeline when the caller fails (issue 14 item 8): the writer thread never
// writes into the caller's memory, so a buffer that dies while the caller unwinds from an error
// (RunRender's loop-local figure bytes) is never touched, and the pipeline's destructor joins.
#include "app/frame_pipeline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/error.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / ("frame_pipeline_fault_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// a picture whose PNG takes the writer a while to encode (noise does not compress)
Image Noise(int seed) {
  Image image(640, 480);
  std::uint32_t x = 2463534242u + static_cast<std::uint32_t>(seed);
  for (std::uint8_t& b : image.rgba) {
    x ^= x << 13, x ^= x >> 17, x ^= x << 5;
    b = static_cast<std::uint8_t>(x);
  }
  return image;
}

// waits, generously, for the writer to have renamed `path` into place
bool AppearsWithin(const fs::path& path, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!fs::exists(path)) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// The old pipeline copied the bytes into `keep` on its own thread, right after the write: a caller
// unwinding from an error had freed that buffer by then (SIGSEGV in FramePipeline::Process). Now
// the copy is made by the caller's Finish(): a pipeline left without one writes nothing there.
TEST(FramePipelineFaultTest, KeepIsWrittenOnlyByTheCallersFinish) {
  for (const int depth : {1, 2}) {
    const fs::path dir = Scratch("keep_" + std::to_string(depth));
    OutputFolder out(dir.string());
    std::vector<std::uint8_t> kept;
    {
      FramePipeline pipeline(&out, PngOptions{}, depth);
      pipeline.Submit(Noise(1), "frames/a.png", {&kept});
      ASSERT_TRUE(AppearsWithin(dir / "frames/a.png", std::chrono::seconds(60))) << depth;
      // the caller fails here: no Finish(); the destructor joins the writer
    }
    EXPECT_TRUE(kept.empty()) << depth << ": the writer thread wrote into the caller's buffer";
  }
}

// A producer that throws while the writer still encodes a frame with a `keep` into a buffer of the
// producer's scope, as RunRender's loop does when a camera or a draw fails on the GL thread: the
// buffer is freed first, then the pipeline; the error is the producer's own. (Under
// -fsanitize=address the old code reported a heap-use-after-free here.)
TEST(FramePipelineFaultTest, ProducerErrorWhileWriterHoldsAKeep) {
  for (const int depth : {0, 1, 3}) {
    const fs::path dir = Scratch("producer_" + std::to_string(depth));
    OutputFolder out(dir.string());
    std::string message;
    try {
      FramePipeline pipeline(&out, PngOptions{}, depth);
      for (int view = 0; view < 3; ++view) {
        auto figure = std::make_unique<std::vector<std::uint8_t>>();  // loop-local, as figure_png
        pipeline.Submit(Noise(view), "frames/v" + std::to_string(view) + "_0.png", {figure.get()});
        if (view == 1) throw InputError(SourceLoc{"scenes/x.toml", 43, 1}, "view 'v1': at t = 4.000 s ...");
        pipeline.Finish();
        EXPECT_FALSE(figure->empty()) << depth;
      }
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_EQ(message, "scenes/x.toml:43:1: error: view 'v1': at t = 4.000 s ...") << depth;
    // what was written is whole, the frame of view 0 among it
    EXPECT_EQ(out.entries().size() >= 1, true) << depth;
    for (const OutputFolder::Entry& e : out.entries()) {
      std::ifstream in(dir / e.path, std::ios::binary);
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(bytes.size(), e.bytes) << e.path;
    }
  }
}

// After Finish() the kept bytes are the frame's PNG, whether the frame had a file or not
TEST(FramePipelineFaultTest, FinishDeliversKeptBytes) {
  for (const int depth : {0, 1, 2}) {
    const fs::path dir = Scratch("deliver_" + std::to_string(depth));
    OutputFolder out(dir.string());
    FramePipeline pipeline(&out, PngOptions{}, depth);
    std::vector<std::uint8_t> with_file, without_file, twice_a, twice_b;
    pipeline.Submit(Noise(3), "frames/a.png", {&with_file});
    pipeline.Submit(Noise(4), "", {&without_file});
    pipeline.Submit(Noise(5), "", {&twice_a, &twice_b});
    pipeline.Finish();
    EXPECT_EQ(with_file, EncodePng(Noise(3))) << depth;
    EXPECT_EQ(without_file, EncodePng(Noise(4))) << depth;
    EXPECT_EQ(twice_a, EncodePng(Noise(5))) << depth;
    EXPECT_EQ(twice_b, twice_a) << depth;
    EXPECT_EQ(out.entries().size(), 1u) << depth;
  }
}

// A writer error and then a producer error: the writer's is rethrown where the caller next meets
// the pipeline; the producer's own, thrown first, wins when it comes before that
TEST(FramePipelineFaultTest, WriterErrorThenProducerError) {
  const fs::path dir = Scratch("both");
  OutputFolder out(dir.string());
  std::ofstream(dir / "blocked") << "a file where a folder should be";
  std::string message;
  try {
    FramePipeline pipeline(&out, PngOptions{}, 1);
    std::vector<std::uint8_t> kept;
    pipeline.Submit(Noise(6), "blocked/a.png", {&kept});
    throw std::runtime_error("the GL thread failed");
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  // the GL thread's own error is what surfaces, not the writer's, and the destructor did not hang
  EXPECT_EQ(message, "the GL thread failed");
}

}  // namespace
}  // namespace unfurl
