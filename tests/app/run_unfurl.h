// Runs build/unfurl as a child process and captures its exit code, stdout and stderr (tests only).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tool_check.h"  // Have(): whether a program is installed

namespace unfurl::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// `args` is passed to the shell as written: quote what needs quoting. `env` ("LP_NUM_THREADS=1")
// is set for the child only.
inline RunResult RunUnfurl(const std::string& args, const std::string& env = "") {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_scratch";
  std::filesystem::create_directories(dir);
  static int counter = 0;
  const std::string stem = (dir / ("run" + std::to_string(::getpid()) + "_" + std::to_string(counter++))).string();
  const std::string command = std::string("cd '" UNFURL_SOURCE_DIR "' && ") +
                              (env.empty() ? "" : "env " + env + " ") +
                              "'" UNFURL_BINARY_DIR "/unfurl' " + args + " >'" + stem + ".out' 2>'" +
                              stem + ".err'";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = ReadText(stem + ".out");
  result.err = ReadText(stem + ".err");
  std::filesystem::remove(stem + ".out");
  std::filesystem::remove(stem + ".err");
  return result;
}

// ffprobe's view of a video's first stream, "codec,width,height,pix_fmt,frames\n" (frames counted
// by decoding them all); "" when ffprobe cannot be run
inline std::string ProbeVideo(const std::filesystem::path& video) {
  const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 '" +
                              video.string() + "'";
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  ::pclose(pipe);
  return out;
}

// writes a file under the scratch folder and returns its path
inline std::string WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

}  // namespace unfurl::testing
