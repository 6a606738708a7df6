#include "airbrush/render/internal/gl_program.h"

#include <string>

#include "airbrush/core/error.h"

namespace airbrush {
namespace {

GLuint compile(const char* name, GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    std::string msg(log);
    for (char& c : msg)
      if (c == '\n') c = ' ';
    throw Error(std::string("shader ") + name, "compile failed: " + msg, Error::Kind::internal);
  }
  return s;
}

// `source` with `defines` after its first line (the #version line, which must come first).
std::string with_defines(const std::string& source, const std::string& defines) {
  const std::size_t eol = source.find('\n');
  if (eol == std::string::npos) return source + "\n" + defines;
  return source.substr(0, eol + 1) + defines + source.substr(eol + 1);
}

}  // namespace

GlProgram::GlProgram(const char* name, const char* vertex, const char* fragment, const char* geometry) {
  id_ = glCreateProgram();
  GLuint shaders[3] = {compile(name, GL_VERTEX_SHADER, vertex), compile(name, GL_FRAGMENT_SHADER, fragment),
                       geometry ? compile(name, GL_GEOMETRY_SHADER, geometry) : 0};
  for (GLuint s : shaders)
    if (s) glAttachShader(id_, s);
  glLinkProgram(id_);
  for (GLuint s : shaders)
    if (s) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    throw Error(std::string("shader ") + name, std::string("link failed: ") + log, Error::Kind::internal);
  }
}

const GlProgram& GlProgramVariants::get(const std::string& defines) {
  const auto found = programs_.find(defines);
  if (found != programs_.end()) return found->second;
  const std::string vertex = with_defines(vertex_, defines), fragment = with_defines(fragment_, defines);
  return programs_.emplace(defines, GlProgram(name_.c_str(), vertex.c_str(), fragment.c_str())).first->second;
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

}  // namespace airbrush
