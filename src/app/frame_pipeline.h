// The render/encode pipeline: frames are PNG-encoded and written on a second thread while the
// caller (who owns the GL context) renders the next one. Bounded, so memory stays flat.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/image.h"
#include "image/png.h"
#include "output/file_writer.h"

namespace unfurl {

class FramePipeline {
 public:
  // Wall time of the second thread's stages, summed over the frames, seconds.
  struct Times {
    double encode_s = 0.0;
    double write_s = 0.0;  // OutputFolder::Write: the file, its rename and its hash
  };

  // Writes through `out`, which must outlive the pipeline and which the caller must not write
  // through between a Submit() and the next Finish(). `depth` is how many frames may wait behind
  // the one being encoded (at most depth + 2 Images exist at once); 0 encodes and writes on the
  // caller's thread, with no second thread (the serial reference the tests compare against).
  // Throws std::system_error when the thread cannot be started.
  FramePipeline(OutputFolder* out, const PngOptions& png, int depth);
  // Stops the thread and joins it: the frame being written is finished, frames still queued and
  // PNG bytes not yet copied to their `keep`s are dropped (the caller is unwinding from an error).
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // An Image to render the next frame into: one whose frame has been written, or a new one.
  Image TakeImage();

  // Queues `image` to be encoded and written to `relative_path` under the output folder (no file
  // when the path is empty); the PNG bytes are also copied to each of `keep` by the Finish() that
  // follows, on the caller's thread (the second thread never touches the caller's memory, so a
  // buffer that dies while the caller unwinds from an error is never written: each of `keep` must
  // live until that Finish() only); `meta` goes into its manifest entry (OutputFolder::Write).
  // Blocks while `depth` frames wait. Rethrows, with its own type and text, the first error of an
  // earlier frame's encode or write; after one nothing more is written.
  void Submit(Image image, std::string relative_path, std::vector<std::vector<std::uint8_t>*> keep = {},
              std::string meta = "");

  // Waits until every queued frame is written and copies their PNG bytes to their `keep`s;
  // rethrows the first error as Submit does.
  void Finish();

  // the second thread's times so far; complete after Finish()
  Times times() const;

 private:
  struct Job {
    Image image;
    std::string path;
    std::vector<std::vector<std::uint8_t>*> keep;
    std::string meta;
  };
  // a written frame's PNG bytes for its `keep`s, held until the caller's Finish()
  struct Kept {
    std::vector<std::vector<std::uint8_t>*> keep;
    std::vector<std::uint8_t> png;
  };

  // encodes and writes one frame into png_ (reused from frame to frame); throws as Submit says
  void Process(const Job& job, Times* times);
  // copies the written frames' bytes to their `keep`s; on the caller's thread, with mutex_ held
  void DeliverLocked();
  void Run();
  void RethrowLocked();

  OutputFolder* out_;
  PngOptions png_options_;
  std::size_t depth_;
  std::vector<std::uint8_t> png_;

  mutable std::mutex mutex_;
  std::condition_variable work_;   // a job is queued, or stop
  std::condition_variable space_;  // a job is done
  std::deque<Job> queue_;
  std::vector<Image> free_;  // Images whose frames are written, for TakeImage()
  std::vector<Kept> kept_;   // bytes the second thread made for the caller's `keep`s
  bool busy_ = false;        // the thread holds a job it took from the queue
  bool stop_ = false;
  std::exception_ptr error_;
  Times times_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace unfurl
