// The render/encode pipeline (frame_pipeline.h): one encoder/writer thread behind a bounded queue.
#include "app/frame_pipeline.h"

#include <chrono>
#include <utility>

namespace unfurl {

namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

FramePipeline::FramePipeline(OutputFolder* out, const PngOptions& png, int depth)
    : out_(out), png_options_(png), depth_(depth > 0 ? static_cast<std::size_t>(depth) : 0) {
  if (depth_ > 0) thread_ = std::thread([this] { Run(); });
}

FramePipeline::~FramePipeline() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
    kept_.clear();
  }
  work_.notify_all();
  thread_.join();
}

Image FramePipeline::TakeImage() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) return Image();
  Image image = std::move(free_.back());
  free_.pop_back();
  return image;
}

void FramePipeline::Submit(Image image, std::string relative_path, std::vector<std::vector<std::uint8_t>*> keep,
                           std::string meta) {
  Job job{std::move(image), std::move(relative_path), std::move(keep), std::move(meta)};
  if (depth_ == 0) {
    Process(job, &times_);
    for (std::vector<std::uint8_t>* kept : job.keep) *kept = png_;
    free_.push_back(std::move(job.image));
    return;
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [this] { return error_ != nullptr || queue_.size() < depth_; });
    RethrowLocked();
    queue_.push_back(std::move(job));
  }
  work_.notify_one();
}

void FramePipeline::Finish() {
  if (depth_ == 0) return;
  std::unique_lock<std::mutex> lock(mutex_);
  space_.wait(lock, [this] { return error_ != nullptr || (queue_.empty() && !busy_); });
  RethrowLocked();
  DeliverLocked();
}

void FramePipeline::DeliverLocked() {
  for (Kept& k : kept_) {
    for (std::vector<std::uint8_t>* keep : k.keep) *keep = k.png;
  }
  kept_.clear();
}

FramePipeline::Times FramePipeline::times() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return times_;
}

void FramePipeline::Process(const Job& job, Times* times) {
  const auto start = std::chrono::steady_clock::now();
  EncodePng(job.image, png_options_, &png_);
  const double encode_s = SecondsSince(start);
  const auto written = std::chrono::steady_clock::now();
  if (!job.path.empty()) out_->Write(job.path, png_, job.meta);
  times->encode_s += encode_s;
  times->write_s += SecondsSince(written);
}

void FramePipeline::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    // after an error nothing more is written: the queued frames are only handed back
    if (error_ == nullptr) {
      lock.unlock();
      Times times;
      std::exception_ptr error;
      try {
        Process(job, &times);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      times_.encode_s += times.encode_s;
      times_.write_s += times.write_s;
      if (error != nullptr && error_ == nullptr) error_ = error;
      // the bytes wait for the caller's Finish(): this thread writes nothing the caller owns
      if (error == nullptr && !job.keep.empty()) kept_.push_back(Kept{std::move(job.keep), png_});
    }
    free_.push_back(std::move(job.image));
    busy_ = false;
    space_.notify_all();
  }
}

void FramePipeline::RethrowLocked() {
  if (error_ != nullptr) std::rethrow_exception(error_);
}

}  // namespace unfurl
