// Videos from a numbered PNG sequence through the ffmpeg program, when it is installed: MP4
// (H.264, yuv420p, sizes rounded down to even) and GIF (a palette made from the frames). ffmpeg is
// optional at run time (DESIGN.md); its absence is reported, never a crash, and the frames stay.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace unfurl {

enum class VideoFormat { kMp4, kGif };

// "mp4" or "gif", or "none" (no video: nullopt); throws InputError naming `what` (the option) and
// every accepted value otherwise: "--video: expected mp4, gif or none, got 'avi'".
std::optional<VideoFormat> ParseVideoFormat(const std::string& what, const std::string& text);
const char* Extension(VideoFormat format);

struct VideoJob {
  std::string frame_pattern;  // printf pattern of the frames, e.g. "out/x/frames/iso_%05d.png"
  int first_frame = 0;
  int frame_count = 0;
  double fps = 24.0;
  VideoFormat format = VideoFormat::kMp4;
};

// The ffmpeg program to run: $UNFURL_FFMPEG when set (tests point it at a missing or failing
// program), else "ffmpeg" found on PATH. Empty when there is none.
std::string FindFfmpeg();

// The ffmpeg arguments for `job` writing to `output` (after the program name): quiet, no stdin,
// bit-exact muxing and no metadata, so the same frames give the same bytes.
std::vector<std::string> FfmpegArguments(const VideoJob& job, const std::string& output);

// Runs ffmpeg on `job` and returns the video's bytes. `ffmpeg` is the program (FindFfmpeg()).
// The video is made under a temporary name beside `temp_dir`'s other files and removed after,
// whatever happens. Throws SystemError "ffmpeg: error: <its last line of stderr>" when ffmpeg fails
// or cannot be run, and InputError when the job is malformed (no frames, fps not positive).
std::vector<std::uint8_t> EncodeVideo(const std::string& ffmpeg, const VideoJob& job, const std::string& temp_dir);

}  // namespace unfurl
