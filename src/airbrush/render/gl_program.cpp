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
