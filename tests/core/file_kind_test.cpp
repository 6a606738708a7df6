// One rule for what a file is by its name.
#include <gtest/gtest.h>

#include "airbrush/core/file_kind.h"

namespace airbrush {
namespace {

TEST(FileKind, ExtensionsAnyCaseAndThroughGzip) {
  EXPECT_EQ(lower_extension("a/B.PNG"), ".png");
  EXPECT_EQ(lower_extension("noext"), "");
  EXPECT_EQ(format_extension("head.PLY.gz"), ".ply");
  EXPECT_EQ(format_extension("x.gz"), "");
  EXPECT_EQ(lower_case("MiXeD.Obj"), "mixed.obj");
  EXPECT_EQ(file_kind("look.JSON"), FileKind::look);
  // A painting is an image whatever its format: a recent .exr painting must not open as a mesh.
  for (const char* image : {"p.png", "p.jpg", "p.JPEG", "painting.exr"})
    EXPECT_EQ(file_kind(image), FileKind::image);
  for (const char* mesh : {"m.obj", "m.ply.gz", "m.OFF", "m.stl", "m.gltf", "m.glb"})
    EXPECT_EQ(file_kind(mesh), FileKind::mesh) << mesh;
  EXPECT_EQ(file_kind("notes.txt"), FileKind::unknown);
}

}  // namespace
}  // namespace airbrush
