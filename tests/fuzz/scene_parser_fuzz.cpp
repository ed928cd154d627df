// libFuzzer target: scene text into ParseScene (src/scene/scene_parser.h), which reads no file.
// An InputError is the parser's expected answer to bad text; anything else -- a crash, a sanitizer
// report, a leak, a hang, any other exception escaping -- is a finding (run_scene_parser_fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "scene/scene_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // a relative path, as a user's: part files resolve against "scenes/" lexically, never opened
    unfurl::ParseScene(text, "scenes/fuzz.toml");
  } catch (const unfurl::InputError&) {
    // bad input, told as such: the outcome the parser promises
  }
  return 0;
}
