// A linked GLSL program made from embedded sources: "#version 450 core", the common file, then
// the stage's own file, as separate source strings. Compile errors name the file and line.
#pragma once

#include <string>

#include "render/gl_api.h"

namespace unfurl {

// One file's text under the name that errors will carry ("shaders/mesh.frag").
struct ShaderFile {
  std::string path;
  std::string source;
};

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Compiles and links common + vertex and common + fragment with the current GL context.
  // Throws SystemError "shaders/mesh.frag:12: error: <driver's text>" on a compile error,
  // and SystemError naming both files on a link error.
  ShaderProgram(const ShaderFile& common, const ShaderFile& vertex, const ShaderFile& fragment);
  // The embedded "shaders/<name>.vert" and ".frag" with "shaders/common.glsl".
  // Throws SystemError when a file was not embedded, or as above.
  static ShaderProgram FromEmbedded(const std::string& name);

  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return id_; }
  // -1 when the uniform does not exist or was optimised away (GL ignores writes to -1)
  GLint Uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

// Rewrites a Mesa info log, whose lines count through the "#version" line, the common file
// (common_lines lines) and the stage file, into "shaders/mesh.frag:12: error: ...".
// Exposed for tests.
std::string RewriteShaderLog(const std::string& log, const std::string& common_path,
                             int common_lines, const std::string& stage_path);

}  // namespace unfurl
