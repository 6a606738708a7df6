// GlProgram: a linked GLSL program; GlProgramVariants: one program's sources compiled with different
// #defines, each on first use; and small RAII handles for GL objects (GlBuffer, GlVertexArray,
// GlTexture, GlFramebuffer, GlRenderbuffer), each deleting its object when it goes. Needs a current context.
// Internal to the renderer: public headers do not include it, so no GL header reaches the library's users.
#pragma once

#include <epoxy/gl.h>

#include <map>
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

/// One program's sources compiled with different `#define`s, each variant made on first use and kept. Where a
/// feature is a define rather than a uniform, a frame that does not use it does not run it: llvmpipe runs
/// both sides of every branch under a mask, so a feature a uniform turns off still costs every pixel.
class GlProgramVariants {
 public:
  GlProgramVariants() = default;
  /// `vertex` and `fragment` each begin with their `#version` line; the defines go after it, in both.
  GlProgramVariants(const char* name, const char* vertex, const char* fragment)
      : name_(name), vertex_(vertex), fragment_(fragment) {}
  /// The program compiled with `defines` (lines such as "#define SAMPLES 4\n"), compiled now if new.
  const GlProgram& get(const std::string& defines);

 private:
  std::string name_, vertex_, fragment_;
  std::map<std::string, GlProgram> programs_;
};

namespace gl_kind {
// How each kind of GL object is made and deleted.
struct Buffer {
  static void make(GLuint* id) { glGenBuffers(1, id); }
  static void drop(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArray {
  static void make(GLuint* id) { glGenVertexArrays(1, id); }
  static void drop(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct Texture {
  static void make(GLuint* id) { glGenTextures(1, id); }
  static void drop(GLuint id) { glDeleteTextures(1, &id); }
};
struct Framebuffer {
  static void make(GLuint* id) { glGenFramebuffers(1, id); }
  static void drop(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct Renderbuffer {
  static void make(GLuint* id) { glGenRenderbuffers(1, id); }
  static void drop(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
}  // namespace gl_kind

/// One GL object's name, owned: made by make(), deleted with the handle (or when another is moved in).
/// Converts to the GLuint it holds, so it passes straight to glBind* and the like; 0 until made.
template <class Kind>
class GlName {
 public:
  GlName() = default;
  static GlName make() {
    GlName name;
    Kind::make(&name.id_);
    return name;
  }
  ~GlName() { reset(); }
  GlName(GlName&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      other.id_ = 0;
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  operator GLuint() const { return id_; }  // NOLINT: implicit on purpose, for the GL calls
  GLuint id() const { return id_; }
  void reset() {
    if (id_) Kind::drop(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

using GlBuffer = GlName<gl_kind::Buffer>;
using GlVertexArray = GlName<gl_kind::VertexArray>;
using GlTexture = GlName<gl_kind::Texture>;
using GlFramebuffer = GlName<gl_kind::Framebuffer>;
using GlRenderbuffer = GlName<gl_kind::Renderbuffer>;

}  // namespace airbrush
