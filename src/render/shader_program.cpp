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

GLuint Compile(GLenum stage, const ShaderFile& common, const ShaderFile& file) {
  const GLuint shader = glCreateShader(stage);
  const std::string common_text = WithFinalNewline(common.source);
  const std::string stage_text = WithFinalNewline(file.source);
  const char* sources[3] = {kPrelude, common_text.c_str(), stage_text.c_str()};
  glShaderSource(shader, 3, sources, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log =
        RewriteShaderLog(InfoLog(shader, false), common.path, CountLines(common_text), file.path);
    glDeleteShader(shader);
    ThrowFromLog(log, file.path);
  }
  return shader;
}

}  // namespace

std::string RewriteShaderLog(const std::string& log, const std::string& common_path,
                             int common_lines, const std::string& stage_path) {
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
               number.find_first_not_of("0123456789") == std::string::npos;
      if (parsed) {
        int at = std::atoi(number.c_str()) - 1;  // line 1 is the prelude's #version
        std::string path = "<prelude>";
        if (at > common_lines) {
          path = stage_path;
          at -= common_lines;
        } else if (at >= 1) {
          path = common_path;
        } else {
          at = 1;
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
                             const ShaderFile& fragment) {
  const GLuint vs = Compile(GL_VERTEX_SHADER, common, vertex);
  GLuint fs = 0;
  try {
    fs = Compile(GL_FRAGMENT_SHADER, common, fragment);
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
    throw SystemError(vertex.path + " + " + fragment.path, "link failed: " + log);
  }
}

ShaderProgram ShaderProgram::FromEmbedded(const std::string& name) {
  auto load = [](const std::string& path) {
    const char* text = FindEmbeddedShader(path);
    UNFURL_CHECK(text != nullptr);  // every shader is embedded at build time (shaders/CMakeLists.txt)
    return ShaderFile{path, text};
  };
  return ShaderProgram(load(kCommonPath), load("shaders/" + name + ".vert"),
                       load("shaders/" + name + ".frag"));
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
