// Parsing of options and their values.
#include "app/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "core/suggest.h"
#include "scene/scene_limits.h"

namespace unfurl {

std::string ParsedArgs::Get(const std::string& name, const std::string& fallback) const {
  const auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

ParsedArgs ParseArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
                     const std::string& command) {
  ParsedArgs parsed;
  std::vector<std::string_view> names = {"--help"};
  for (const OptionSpec& spec : specs) names.push_back(spec.name);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word.size() < 2 || word[0] != '-' || word == "--") {
      parsed.positional.push_back(word);
      continue;
    }
    if (word == "--help" || word == "-h") {
      parsed.values["--help"] = "";
      continue;
    }
    std::string name = word;
    std::string value;
    bool has_inline_value = false;
    const std::size_t equals = word.find('=');
    if (word.rfind("--", 0) == 0 && equals != std::string::npos) {
      name = word.substr(0, equals);
      value = word.substr(equals + 1);
      has_inline_value = true;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& candidate : specs) {
      if (name == candidate.name || (!candidate.short_name.empty() && name == candidate.short_name)) {
        spec = &candidate;
      }
    }
    if (spec == nullptr) {
      throw InputError("unknown option '" + name + "' for 'unfurl " + command + "'" +
                       DidYouMean(name, names));
    }
    if (spec->takes_value) {
      if (!has_inline_value) {
        if (i + 1 >= args.size()) throw InputError("option '" + spec->name + "' needs a value");
        value = args[++i];
      }
    } else if (has_inline_value) {
      throw InputError("option '" + spec->name + "' takes no value");
    }
    parsed.values[spec->name] = value;
  }
  return parsed;
}

void ParseSize(const std::string& option, const std::string& text, int* width, int* height) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos && x > 0 && x + 1 < text.size();
  if (ok) {
    char* end = nullptr;
    errno = 0;
    const long lw = std::strtol(text.c_str(), &end, 10);
    ok = end == text.c_str() + x && errno == 0;
    const long lh = std::strtol(text.c_str() + x + 1, &end, 10);
    ok = ok && *end == '\0' && errno == 0 && lw >= 0 && lh >= 0 && lw < 100000 && lh < 100000;
    w = static_cast<int>(lw);
    h = static_cast<int>(lh);
  }
  if (!ok) throw InputError(option + ": expected WIDTHxHEIGHT such as 640x360, got '" + text + "'");
  if (w < kMinImageSide || h < kMinImageSide || w > kMaxImageSide || h > kMaxImageSide) {
    throw InputError(option + ": width and height must be in " + std::to_string(kMinImageSide) + ".." +
                     std::to_string(kMaxImageSide) + ", got " + text);
  }
  *width = w;
  *height = h;
}

namespace {

// `text` as a whole number, or InputError "--x: expected a whole number, got '...'"
long ParseWhole(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0) {
    throw InputError(option + ": expected a whole number, got '" + text + "'");
  }
  return value;
}

}  // namespace

int ParseInt(const std::string& option, const std::string& text, int min, int max) {
  const long value = ParseWhole(option, text);
  if (value < min || value > max) {
    throw InputError(option + ": must be in " + std::to_string(min) + ".." + std::to_string(max) +
                     ", got " + text);
  }
  return static_cast<int>(value);
}

double ParseDouble(const std::string& option, const std::string& text, double min, double max) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(value)) {
    throw InputError(option + ": expected a number, got '" + text + "'");
  }
  if (value < min || value > max) {
    char range[96];
    std::snprintf(range, sizeof(range), "%g..%g", min, max);
    throw InputError(option + ": must be in " + range + ", got " + text);
  }
  return value;
}

int ParseMsaa(const std::string& option, const std::string& text) {
  const long samples = ParseWhole(option, text);
  if (!IsMsaaSamples(samples)) throw InputError(option + ": must be " + kMsaaChoices + ", got " + text);
  return static_cast<int>(samples);
}

}  // namespace unfurl
