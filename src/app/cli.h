// Command-line parsing shared by every subcommand: options with values, flags, positionals,
// and errors that name the option and suggest the nearest valid one.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace unfurl {

struct OptionSpec {
  std::string name;       // "--size"
  bool takes_value;       // "--size 640x360" or "--size=640x360"
  std::string short_name; // "-o", or ""
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // by long name
  bool Has(const std::string& name) const { return values.count(name) > 0; }
  std::string Get(const std::string& name, const std::string& fallback = "") const;
};

// Parses args (the words after the subcommand). "--help" is always accepted. Throws InputError:
// "unknown option '--sizee' for 'unfurl render'; did you mean '--size'?",
// "option '--size' needs a value".
ParsedArgs ParseArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
                     const std::string& command);

// Value parsers; each throws InputError naming the option and the text it got.
void ParseSize(const std::string& option, const std::string& text, int* width, int* height);
int ParseInt(const std::string& option, const std::string& text, int min, int max);
double ParseDouble(const std::string& option, const std::string& text, double min, double max);
// the samples a pixel takes: exactly what [render] msaa accepts, with its message
// ("--msaa: must be 1, 2, 4 or 8, got 3")
int ParseMsaa(const std::string& option, const std::string& text);

}  // namespace unfurl
