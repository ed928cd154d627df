// unfurl's entry point: dispatches the subcommand and maps errors to exit codes
// (0 success, 1 images differ, 2 bad input, 3 failure of the machine, 4 a bug: exit_code.h).
// The only catch in unfurl.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/exit_code.h"
#include "core/error.h"
#include "core/suggest.h"

namespace {

const char kUsage[] =
    "unfurl " UNFURL_VERSION " - renders deployable prime-focus antennas in motion\n"
    "\n"
    "usage:\n"
    "  unfurl render [SCENE] [--out DIR] [--size WxH] [--frames N | A:B] [--fps F] [--shard K/N]\n"
    "                [--resume] [--quiet] [--video mp4|gif|none] [--view NAME] [--msaa S] ...\n"
    "  unfurl still  SCENE --at FRACTION [--view NAME] [--size WxH] [--msaa S] -o FILE.png\n"
    "  unfurl solve  SCENE [--csv FILE] [--samples N]\n"
    "  unfurl plot   SCENE [--out DIR]\n"
    "  unfurl check  SCENE\n"
    "  unfurl diff   A.png B.png | DIR_A DIR_B [tolerances] [--diff-image D.png] [--json] [--report DIR]\n"
    "  unfurl assets [--out DIR]\n"
    "  unfurl assemble DIR... --out DIR [--video mp4|gif|none]\n"
    "  unfurl --help | --version\n"
    "\n"
    "Each command takes --help. Exit codes: 0 success, 1 diff found differences,\n"
    "2 bad input (arguments, scene, mesh, a linkage that cannot close), 3 failure of the machine,\n"
    "4 a bug in unfurl (internal error: FILE:LINE: CONDITION),\n"
    "130 a render stopped by Ctrl-C (every written frame whole; --resume finishes it).\n";

int Dispatch(const std::vector<std::string>& words) {
  // no command is a wrong invocation: the usage on stderr, exit 2, as for a wrong argument;
  // asked for, it is the answer: stdout, exit 0
  if (words.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (words[0] == "--version") {
    std::printf("unfurl %s\n", UNFURL_VERSION);
    return 0;
  }
  const std::string& command = words[0];
  // --version works after any command, as --help does
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (words[i] == "--version") {
      std::printf("unfurl %s\n", UNFURL_VERSION);
      return 0;
    }
  }
  const std::vector<std::string> args(words.begin() + 1, words.end());
  if (command == "render") return unfurl::RunRender(args);
  if (command == "still") return unfurl::RunStill(args);
  if (command == "check") return unfurl::RunCheck(args);
  if (command == "solve") return unfurl::RunSolve(args);
  if (command == "plot") return unfurl::RunPlot(args);
  if (command == "diff") return unfurl::RunDiff(args);
  if (command == "assets") return unfurl::RunAssets(args);
  if (command == "assemble") return unfurl::RunAssemble(args);
  throw unfurl::InputError(
      "unknown command '" + command + "'" +
      unfurl::DidYouMean(command, {"render", "still", "check", "solve", "plot", "diff", "assets", "assemble"}) +
      " (unfurl --help lists them)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (...) {
    const unfurl::ExitReport report = unfurl::ReportFor(std::current_exception());
    std::fprintf(stderr, "%s\n", report.message.c_str());
    return report.code;
  }
}
