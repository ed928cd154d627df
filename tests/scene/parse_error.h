// The scene parser's tests: the one-line message ParseScene throws for a text (tests only).
#pragma once

#include <string>
#include <string_view>

#include "scene/scene_parser.h"

namespace unfurl::testing {

// what() of the InputError ParseScene throws for `text` read as `path`, or "no error"
inline std::string ErrorOf(std::string_view text, const std::string& path = "s.toml") {
  try {
    ParseScene(text, path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace unfurl::testing
