// Compiling and linking the embedded GLSL programs, with driver errors mapped to file:line.
#include "render/shader_program.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "render/embedded_shaders.h"

namespace unfurl {
namespace {

constexpr const char* kCommonPath = "shaders/common.glsl";

// Mesa concatenates the source strings and numbers lines across them, always as source 0 (it
// ignores the source number of "#line L S"), so the loader maps a line back to a file by
// counting: one prelude line, then the common file's lines, then the stage's.
constexpr const char* kPrelude = "#version 450 core\n";

int CountLines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// every file must end with a newline, or its last line would run into the next file's first
std::string WithFinalNewline(const std::string& text) {
  return !text.empty() && text.back() == '\n' ? text : text + "\n";
}

std::string InfoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  if (length <= 1) return "";
  std::string log(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  if (is_program) {
    glGetProgramInfoLog(object, length, &written, log.data());
  } else {
    glGetShaderInfoLog(object, length, &written, log.data());
  }
  log.resize(static_cast<std::size_t>(written));
  return log;
}

// Splits "a: error: b" of the first error line into subject "a" and message "b"; the rest of
// the log follows the message on new lines so that nothing the driver said is lost.
[[noreturn]] void ThrowFromLog(const std::string& rewritten, const std::string& fallback_subject) {
  std::istringstream in(rewritten);
  std::string line;
  std::string subject = fallback_subject;
  std::string message;
  std::string rest;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::size_t at = line.find("error: ");
    if (message.empty() && at != std::string::npos) {
      std::string head = line.substr(0, at);
      while (!head.empty() && (head.back() == ' ' || head.back() == ':')) head.pop_back();
      if (!head.empty()) subject = head;
      message = line.substr(at + 7);
    } else {
      rest += "\n" + line;
    }
  }
  if (message.empty()) message = "compilation failed with no error line";
  throw SystemError(subject, message + rest);
}

GLuint Compile(GLenum stage, const std::vector<ShaderFile>& files) {
  const GLuint shader = glCreateShader(stage);
  std::vector<std::string> texts;
  std::vector<const char*> sources = {kPrelude};
  std::vector<std::pair<std::string, int>> lines;
  texts.reserve(files.size());
  for (const ShaderFile& file : files) {
    texts.push_back(WithFinalNewline(file.source));
    lines.emplace_back(file.path, CountLines(texts.back()));
  }
  for (const std::string& text : texts) sources.push_back(text.c_str());
  glShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = RewriteShaderLog(InfoLog(shader, false), lines);
    glDeleteShader(shader);
    ThrowFromLog(log, files.back().path);
  }
  return shader;
}

ShaderFile LoadEmbedded(const std::string& path) {
  const char* text = FindEmbeddedShader(path);
  UNFURL_CHECK(text != nullptr);  // every shader is embedded at build time (src/render/CMakeLists.txt)
  return ShaderFile{path, text};
}

}  // namespace

std::string RewriteShaderLog(const std::string& log, const std::string& common_path,
                             int common_lines, const std::string& stage_path) {
  // the stage's own file as long as any line could be
  return RewriteShaderLog(log, {{common_path, common_lines}, {stage_path, 1 << 30}});
}

std::string RewriteShaderLog(const std::string& log, const std::vector<std::pair<std::string, int>>& files) {
  std::istringstream in(log);
  std::string line;
  std::string out;
  while (std::getline(in, line)) {
    // Mesa writes "0:L(C): kind: text"; anything else passes through unchanged
    std::size_t colon = line.find(':');
    std::size_t paren = line.find('(');
    std::size_t close = line.find("): ");
    bool parsed = colon != std::string::npos && paren != std::string::npos &&
                  close != std::string::npos && colon < paren && paren < close && colon > 0;
    if (parsed) {
      const std::string source = line.substr(0, colon);
      const std::string number = line.substr(colon + 1, paren - colon - 1);
      parsed = source.find_first_not_of("0123456789") == std::string::npos && !number.empty() &&
               number.find_first_not_of("0123456789") == std::string::npos && number.size() < 10;
      if (parsed) {
        int at = std::atoi(number.c_str()) - 1;  // line 1 is the prelude's #version
        std::string path = "<prelude>";
        if (at < 1) {
          at = 1;
        } else {
          for (const auto& [file_path, file_lines] : files) {
            path = file_path;
            if (at <= file_lines) break;
            at -= file_lines;
          }
        }
        line = path + ":" + std::to_string(at) + ": " + line.substr(close + 3);
      }
    }
    if (!out.empty()) out += "\n";
    out += line;
  }
  return out;
}

ShaderProgram::ShaderProgram(const ShaderFile& common, const ShaderFile& vertex,
                             const ShaderFile& fragment)
    : ShaderProgram(std::vector<ShaderFile>{common, vertex}, std::vector<ShaderFile>{common, fragment}) {}

ShaderProgram::ShaderProgram(const std::vector<ShaderFile>& vertex, const std::vector<ShaderFile>& fragment) {
  UNFURL_CHECK(!vertex.empty() && !fragment.empty());
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = Compile(GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDetachShader(id_, vs);
  glDetachShader(id_, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(id_, true);
    glDeleteProgram(id_);
    id_ = 0;
    throw SystemError(vertex.back().path + " + " + fragment.back().path, "link failed: " + log);
  }
}

namespace {
ShaderProgram FromFiles(const std::string& vertex_path, const std::string& fragment_path,
                        const std::vector<std::string>& fragment_includes) {
  const ShaderFile common = LoadEmbedded(kCommonPath);
  std::vector<ShaderFile> fragment = {common};
  for (const std::string& include : fragment_includes) fragment.push_back(LoadEmbedded(include));
  fragment.push_back(LoadEmbedded(fragment_path));
  return ShaderProgram(std::vector<ShaderFile>{common, LoadEmbedded(vertex_path)}, fragment);
}
}  // namespace

ShaderProgram ShaderProgram::FromEmbedded(const std::string& name, const std::vector<std::string>& fragment_includes) {
  return FromFiles("shaders/" + name + ".vert", "shaders/" + name + ".frag", fragment_includes);
}

ShaderProgram ShaderProgram::FullScreen(const std::string& name, const std::vector<std::string>& fragment_includes) {
  return FromFiles("shaders/background.vert", "shaders/" + name + ".frag", fragment_includes);
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

}  // namespace unfurl
