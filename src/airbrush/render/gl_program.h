// GlProgram: a linked GLSL program, and small RAII handles for GL objects. Needs a current context.
#pragma once

#include <epoxy/gl.h>

#include <string>

namespace airbrush {

class GlProgram {
 public:
  GlProgram() = default;
  /// Compiles and links; throws Error (internal) with the driver's log on failure. `geometry` may be null.
  GlProgram(const char* name, const char* vertex, const char* fragment, const char* geometry = nullptr);
  ~GlProgram();
  GlProgram(GlProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  GlProgram& operator=(GlProgram&& other) noexcept;

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace airbrush
