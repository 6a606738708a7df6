// load_mesh over every supported format, written small here, and over every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "../test_support.h"
#include "airbrush/core/error.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;
using test::write_file;

const char* kCubeOff =
    "OFF\n8 6 0\n-1 -1 -1\n1 -1 -1\n-1 1 -1\n1 1 -1\n-1 -1 1\n1 -1 1\n-1 1 1\n1 1 1\n"
    "4 0 4 6 2\n4 1 3 7 5\n4 0 1 5 4\n4 2 6 7 3\n4 0 2 3 1\n4 4 5 7 6\n";

std::string binary_ply(bool big_endian, int faces_to_write = 2) {
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, std::size_t n) {
    std::string bytes(static_cast<const char*>(p), n);
    if (big_endian) std::reverse(bytes.begin(), bytes.end());
    s += bytes;
  };
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (auto& p : v)
    for (float c : p) put(&c, 4);
  const int f[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (int i = 0; i < faces_to_write; ++i) {
    s += static_cast<char>(3);
    for (int idx : f[i]) put(&idx, 4);
  }
  return s;
}

std::string binary_stl() {
  std::string s(80, ' ');
  const std::uint32_t n = 2;
  s.append(reinterpret_cast<const char*>(&n), 4);
  const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (auto& t : tris) {
    s.append(reinterpret_cast<const char*>(t), 48);
    s.append(2, '\0');
  }
  return s;
}

class LoadMesh : public ::testing::Test {
 protected:
  // One folder a test: ctest runs tests in parallel processes.
  fs::path dir = test::output_dir(std::string("load_mesh_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string file(const std::string& name, const std::string& text) {
    write_file(dir / name, text);
    return (dir / name).string();
  }
  // The error message of loading `path`, which must fail with an Error that names the path.
  std::string error_of(const std::string& path) {
    try {
      load_mesh(path);
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), path);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "error must be one line";
      return e.what();
    }
    ADD_FAILURE() << path << " loaded without an error";
    return "";
  }
};

TEST_F(LoadMesh, ObjPolygonsAreTriangulatedAndMaterialsIgnored) {
  const auto path =
      file("quad.obj",
           "mtllib C:\\Users\\artist\\missing.mtl\nusemtl skin\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
           "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\nl 1 2\n");
  const Mesh m = load_mesh(path);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST_F(LoadMesh, ObjWithNegativeIndices) {
  const Mesh m = load_mesh(file("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
}

TEST_F(LoadMesh, PlyAsciiAndBinaryBothEndians) {
  const auto ascii =
      file("a.ply",
           "ply\nformat ascii 1.0\ncomment hi\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
           "end_header\n0 0 0 255\n1 0 0 255\n1 1 0 255\n0 1 0 255\n4 0 1 2 3\n");
  EXPECT_EQ(load_mesh(ascii).triangles.size(), 2u);
  for (bool be : {false, true}) {
    const Mesh m = load_mesh(file(be ? "be.ply" : "le.ply", binary_ply(be)));
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
  }
}

TEST_F(LoadMesh, OffAndItsVariants) {
  EXPECT_EQ(load_mesh(file("cube.off", kCubeOff)).triangles.size(), 12u);
  EXPECT_EQ(load_mesh(file("c.off", "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n3 0 1 2\n"))
                .triangles.size(),
            1u);
  EXPECT_EQ(
      load_mesh(
          file("n.off", "NOFF\n# comment\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2 255 0 0\n"))
          .triangles.size(),
      1u);
  EXPECT_EQ(load_mesh(file("inline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")).triangles.size(), 1u);
}

TEST_F(LoadMesh, StlAsciiAndBinaryAnyExtensionCase) {
  const std::string ascii =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "endsolid t\n";
  EXPECT_EQ(load_mesh(file("t.stl", ascii)).triangles.size(), 1u);
  EXPECT_EQ(load_mesh(file("T.STL", ascii)).triangles.size(), 1u);
  const Mesh m = load_mesh(file("B.Stl", binary_stl()));
  EXPECT_EQ(m.triangles.size(), 2u);
  // STL repeats vertices per facet; topology welds them.
  EXPECT_EQ(build_topology(m).vertex_count(), 4u);
}

TEST_F(LoadMesh, GltfWithEmbeddedBuffer) {
  // One triangle: 3 float positions (36 bytes) then 3 ushort indices (6 bytes, padded to 8).
  const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0,"translation":[0,0,5]}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
    "buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
  const Mesh m = load_mesh(file("tri.gltf", gltf));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_FLOAT_EQ(m.positions[0].z, 5.0f);  // the node transform is applied
}

TEST_F(LoadMesh, GzipCompressedFiles) {
  const auto plain = file("cube.off", kCubeOff);
  ASSERT_EQ(std::system(("gzip -kf '" + plain + "'").c_str()), 0);
  EXPECT_EQ(load_mesh(plain + ".gz").triangles.size(), 12u);
  const auto obj = file("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_EQ(std::system(("gzip -kf '" + obj + "'").c_str()), 0);
  EXPECT_EQ(load_mesh(obj + ".gz").triangles.size(), 1u);
  // A truncated gzip stream is an error, not a crash.
  std::ifstream in(plain + ".gz", std::ios::binary);
  std::string gz((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(error_of(file("cut.off.gz", gz.substr(0, gz.size() / 2))).find("gzip"), std::string::npos);
}

TEST_F(LoadMesh, ObjBlankLinesCommentsAndCrlfAreSkippedAndLineNumbersStayTheFiles) {
  // 100,001 empty lines (not a multiple of the eight skipped at a time), indented and CRLF lines, comments.
  const std::string pad(100'001, '\n');
  const Mesh m = load_mesh(file("padded.obj", "# head\r\n" + pad + "  v 0 0 0\r\n\t v 1 0 0\n \r\n" + pad +
                                                  "v 0 1 0 # third\n#f 9 9 9\nf 1 2 3\r\n" + pad));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
  const std::string e = error_of(file("padded_nan.obj", "v 0 0 0\n\n\n# c\n   \r\n" + pad + "v 1 nan 0\n"));
  EXPECT_NE(e.find("line " + std::to_string(6 + pad.size()) + ":"), std::string::npos) << e;
}

TEST_F(LoadMesh, GzipThatInflatesPastItsRatioLimitIsRefusedEarly) {
  // 80 MB of empty lines after a triangle: about 80 KB compressed, a thousand times smaller.
  const auto obj = file("pad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + std::string(80'000'000, '\n'));
  ASSERT_EQ(std::system(("gzip -kf9 '" + obj + "'").c_str()), 0);
  fs::remove(obj);
  const std::string e = error_of(obj + ".gz");
  EXPECT_NE(e.find("100 times its size"), std::string::npos) << e;
  EXPECT_NE(e.find("gzip bomb"), std::string::npos) << e;
  // The trailer's stated size only sizes the first buffer: one that lies (tiny, or 4 GiB) is found out by
  // zlib's length check, after inflating no more than the limits allow.
  const auto tri = file("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_EQ(std::system(("gzip -kf '" + tri + "'").c_str()), 0);
  std::ifstream in(tri + ".gz", std::ios::binary);
  std::string gz((std::istreambuf_iterator<char>(in)), {});
  for (const char stated : {'\x01', '\xff'}) {
    gz.replace(gz.size() - 4, 4, std::string(4, stated));
    EXPECT_NE(error_of(file("lies.obj.gz", gz)).find("corrupt"), std::string::npos);
  }
}

TEST_F(LoadMesh, BadInputsGiveOneLineErrorsNamingTheFile) {
  EXPECT_NE(error_of((dir / "nope.obj").string()).find("no such file"), std::string::npos);
  EXPECT_NE(error_of(dir.string()).find("directory"), std::string::npos);
  EXPECT_NE(error_of(file("empty.ply", "")).find("empty"), std::string::npos);
  const std::string ply = binary_ply(false);
  EXPECT_NE(error_of(file("truncated.ply", ply.substr(0, ply.size() - 7))).find("truncated"),
            std::string::npos);
  EXPECT_NE(error_of(file("short.ply", binary_ply(false, 1))).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")).find("out-of-range"),
            std::string::npos);
  EXPECT_NE(error_of(file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")).find("out-of-range"),
            std::string::npos);
  EXPECT_NE(error_of(file("range.ply",
                          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                          "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"))
                .find("out-of-range"),
            std::string::npos);
  EXPECT_NE(error_of(file("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")).find("non-finite"),
            std::string::npos);
  EXPECT_NE(error_of(file("inf.off", "OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n")).find("non-finite"),
            std::string::npos);
  EXPECT_NE(error_of(file("huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n")).find("impossible"),
            std::string::npos);
  EXPECT_NE(error_of(file("truncated.off", "OFF\n2000000 2000000 0\n0 0 0\n")).find("truncated"),
            std::string::npos);
  // NaN counts and indices are refused, not cast.
  EXPECT_NE(error_of(file("nan.off", "OFF\nnan nan 0\n")).find("impossible"), std::string::npos);
  EXPECT_NE(
      error_of(file("nan_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 nan 2\n")).find("out-of-range"),
      std::string::npos);
  EXPECT_NE(error_of(file("nan.ply",
                          "ply\nformat ascii 1.0\nelement vertex nan\nproperty float x\n"
                          "property float y\nproperty float z\nend_header\n"))
                .find("impossible"),
            std::string::npos);
  EXPECT_NE(error_of(file("listcount.ply",
                          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n1e300 0 1 2\n"))
                .find("bad vertex count"),
            std::string::npos);
  EXPECT_NE(error_of(file("huge.ply",
                          "ply\nformat binary_little_endian 1.0\nelement vertex 3000000000\n"
                          "property float x\nproperty float y\nproperty float z\nend_header\n"))
                .find("impossible"),
            std::string::npos);
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>((i * 2654435761u) >> 13);
  for (const char* name :
       {"garbage.obj", "garbage.ply", "garbage.off", "garbage.stl", "garbage.glb", "garbage.gltf"})
    error_of(file(name, garbage));
  error_of(file("noext", kCubeOff));
  error_of(file("points.obj", "v 0 0 0\nv 1 0 0\np 1 2\n"));
}

}  // namespace
}  // namespace airbrush
