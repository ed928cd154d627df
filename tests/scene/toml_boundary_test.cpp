// toml++ is a library we do not control: what the Debian 12 build (3.3.0) does with the non-ASCII
// text whose whitespace test reaches TOML_UNREACHABLE in its source (marzer/tomlplusplus#190, #295,
// tests/fuzz/README.md). The shipped library must keep every such character in a string or a
// comment as written, and refuse it as a bare key with a message at its line, not crash or hang.
#include <gtest/gtest.h>

#include <string>

#include "parse_error.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

using testing::ErrorOf;

std::string Utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

// the code points of the library's bug: U+00A1..U+0499 and U+2FDE..U+33D8
template <typename F>
void ForEachSuspect(F f) {
  for (char32_t c = 0xA1; c <= 0x499; ++c) f(c);
  for (char32_t c = 0x2FDE; c <= 0x33D8; ++c) f(c);
}

TEST(TomlBoundaryTest, NonAsciiInAStringOrCommentIsKeptAsWritten) {
  ForEachSuspect([&](char32_t c) {
    const std::string text = "[scene]  # " + Utf8(c) + "\ntitle = \"a" + Utf8(c) + "b\"\n";
    const SceneDesc scene = ParseScene(text, "s.toml");
    EXPECT_EQ(scene.title.value, "a" + Utf8(c) + "b") << "U+" << std::hex << static_cast<unsigned>(c);
  });
}

TEST(TomlBoundaryTest, NonAsciiAsABareKeyIsAnErrorAtItsLine) {
  ForEachSuspect([&](char32_t c) {
    const std::string message = ErrorOf("[scene]\n" + Utf8(c) + "1 = 1\n");
    EXPECT_EQ(message.rfind("s.toml:2:", 0), 0u) << "U+" << std::hex << static_cast<unsigned>(c) << ": " << message;
    EXPECT_NE(message.find("error: "), std::string::npos) << message;
  });
}

}  // namespace
}  // namespace unfurl
