// ffmpeg run as a child process (posix_spawn), its stderr kept for the message.
#include "output/video.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"

extern char** environ;

namespace unfurl {

namespace fs = std::filesystem;

std::optional<VideoFormat> ParseVideoFormat(const std::string& what, const std::string& text) {
  if (text == "mp4") return VideoFormat::kMp4;
  if (text == "gif") return VideoFormat::kGif;
  if (text == "none") return std::nullopt;
  throw InputError(what + ": expected mp4, gif or none, got '" + text + "'");
}

const char* Extension(VideoFormat format) { return format == VideoFormat::kMp4 ? "mp4" : "gif"; }

std::string FindFfmpeg() {
  if (const char* forced = std::getenv("UNFURL_FFMPEG"); forced != nullptr) return forced;
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::vector<std::string> FfmpegArguments(const VideoJob& job, const std::string& output) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", job.fps);
  // -xerror: a frame that cannot be read stops ffmpeg, rather than a video a frame short
  std::vector<std::string> args = {"-hide_banner", "-nostdin", "-loglevel", "error", "-xerror", "-y",
                                   "-framerate", rate, "-start_number", std::to_string(job.first_frame),
                                   "-i", job.frame_pattern, "-frames:v", std::to_string(job.frame_count)};
  if (job.format == VideoFormat::kMp4) {
    // H.264 in yuv420p plays everywhere, and 4:2:0 needs even sizes: drop an odd last row or column.
    // Two encoder threads, always: x264 writes its settings, thread count included, into the
    // stream, so a fixed count keeps the bytes the same on every machine.
    args.insert(args.end(), {"-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-preset", "medium",
                             "-crf", "18", "-pix_fmt", "yuv420p", "-threads", "2", "-movflags", "+faststart",
                             "-fflags", "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1", "-f", "mp4"});
  } else {
    // one palette of 256 colours made from every frame, dithered with Sierra's light kernel
    args.insert(args.end(), {"-filter_complex", "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
                             "-loop", "0", "-fflags", "+bitexact", "-map_metadata", "-1", "-f", "gif"});
  }
  args.push_back(output);
  return args;
}

namespace {

std::string LastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return "";
  const std::size_t start = text.find_last_of('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// removes the files it names when it goes
struct TempFiles {
  std::vector<std::string> paths;
  ~TempFiles() {
    for (const std::string& p : paths) ::unlink(p.c_str());
  }
};

}  // namespace

std::vector<std::uint8_t> EncodeVideo(const std::string& ffmpeg, const VideoJob& job, const std::string& temp_dir) {
  if (job.frame_count < 1) throw InputError("video: no frames to encode");
  if (!(job.fps > 0.0 && std::isfinite(job.fps))) throw InputError("video: fps must be positive");
  if (ffmpeg.empty()) throw SystemError("ffmpeg", "not installed (Debian: ffmpeg)");

  const std::string stem = (fs::path(temp_dir) / (".video-" + std::to_string(::getpid()))).string();
  TempFiles temps;
  const std::string video = stem + "." + Extension(job.format);
  const std::string log = stem + ".log";
  // ffmpeg's names: free, or a regular file an earlier process of this pid left (removed); a
  // link, FIFO, device or folder there is never written through nor removed
  for (const std::string& p : {video, log}) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) continue;
    if (!S_ISREG(st.st_mode)) {
      throw InputError(SourceLoc{p, 0, 0}, std::string(S_ISLNK(st.st_mode) ? "a symbolic link" : "something not a regular file") +
                                              " is in the way of the video's temporary file: unfurl replaces only regular files");
    }
    ::unlink(p.c_str());
  }
  temps.paths = {video, log};

  std::vector<std::string> args = FfmpegArguments(job, video);
  args.insert(args.begin(), ffmpeg);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw SystemError("ffmpeg", "cannot run " + ffmpeg + ": " + std::strerror(spawned));

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw SystemError("ffmpeg", std::string("cannot wait for it: ") + std::strerror(errno));
  }
  const std::string said = LastLine(ReadAll(log));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    // a program that cannot be executed at all: posix_spawn's child exits 127
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && said.empty()) {
      throw SystemError("ffmpeg", "cannot run " + ffmpeg);
    }
    throw SystemError("ffmpeg", (said.empty() ? std::string("failed") : said) + " (" + how + ")");
  }
  const std::string bytes = ReadAll(video);
  if (bytes.empty()) throw SystemError("ffmpeg", "wrote no video" + (said.empty() ? "" : ": " + said));
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

}  // namespace unfurl
