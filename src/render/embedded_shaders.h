// The GLSL files of shaders/, compiled into the binary by cmake/embed_shaders.cmake.
// Private to src/render/.
#pragma once

#include <string_view>

namespace unfurl {

struct EmbeddedShader {
  const char* path;    // relative to the source root, e.g. "shaders/mesh.frag"
  const char* source;  // the file's text, ending with a newline
};

// defined in the generated embedded_shaders.cpp
extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

// The embedded text of `path` ("shaders/mesh.frag"), or nullptr when no such file was embedded.
inline const char* FindEmbeddedShader(std::string_view path) {
  for (int i = 0; i < kEmbeddedShaderCount; ++i) {
    if (path == kEmbeddedShaders[i].path) return kEmbeddedShaders[i].source;
  }
  return nullptr;
}

}  // namespace unfurl
