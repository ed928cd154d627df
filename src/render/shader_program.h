// A linked GLSL program made from embedded sources: "#version 450 core", the common file, then
// the stage's own file, as separate source strings. Compile errors name the file and line.
#pragma once

#include <string>
#include <vector>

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
  // Each stage from its files in order (the common file first, the stage's own last), as above.
  ShaderProgram(const std::vector<ShaderFile>& vertex, const std::vector<ShaderFile>& fragment);
  // The embedded "shaders/<name>.vert" and ".frag" with "shaders/common.glsl", and the embedded
  // `fragment_includes` ("shaders/lighting.glsl") between the common file and the fragment file.
  // Throws SystemError when a file was not embedded, or as above.
  static ShaderProgram FromEmbedded(const std::string& name, const std::vector<std::string>& fragment_includes = {});
  // A full-screen pass: shaders/background.vert's triangle and "shaders/<name>.frag", with the
  // common file and `fragment_includes` as above.
  static ShaderProgram FullScreen(const std::string& name, const std::vector<std::string>& fragment_includes = {});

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
// The same for any number of files: each one's path and line count, in the order compiled.
std::string RewriteShaderLog(const std::string& log, const std::vector<std::pair<std::string, int>>& files);

}  // namespace unfurl
