// The renderer's public headers bring no OpenGL header with them: a user of the library (the CLI, Python,
// a host application with its own GL loader) includes them without GL's names or macros.
#include "airbrush/lines/camera.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/portrait.h"
#include "airbrush/render/render_vector.h"
#include "airbrush/render/renderer.h"

#if defined(GL_TRUE) || defined(__gl_h_) || defined(EPOXY_GL_H) || defined(__EPOXY_GL_H)
#error "a public render header includes an OpenGL header"
#endif

#include <gtest/gtest.h>

#include <type_traits>

namespace airbrush {
namespace {

TEST(PublicHeaders, TheRendererIsUsableWithoutGlHeaders) {
  // Compiling this file is the test; the renderer owns GL objects, so it is not copyable.
  EXPECT_FALSE(std::is_copy_constructible_v<Renderer>);
  EXPECT_TRUE(std::is_destructible_v<Renderer>);
}

}  // namespace
}  // namespace airbrush
