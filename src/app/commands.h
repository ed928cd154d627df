// The subcommands of unfurl (DESIGN.md's command-line contract). Each returns the exit code it
// decided (0, or 1 for a diff that failed) and throws InputError / SystemError for the rest.
#pragma once

#include <string>
#include <vector>

namespace unfurl {

int RunRender(const std::vector<std::string>& args);
int RunStill(const std::vector<std::string>& args);
int RunCheck(const std::vector<std::string>& args);
int RunSolve(const std::vector<std::string>& args);
int RunPlot(const std::vector<std::string>& args);
int RunDiff(const std::vector<std::string>& args);
int RunAssets(const std::vector<std::string>& args);
int RunAssemble(const std::vector<std::string>& args);

}  // namespace unfurl
