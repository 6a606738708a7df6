#include "airbrush/geometry/load_mesh.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/core/limits.h"
#include "airbrush/core/read_file.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/geometry/procedural.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

bool is_gzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// The inflated size a gzip member states in its trailer (ISIZE, modulo 4 GiB), to size the output once; it
// is only a hint (the file may lie or hold several members).
std::size_t stated_inflated_size(const std::string& bytes) {
  if (bytes.size() < 18) return 0;
  std::uint32_t size = 0;
  for (int k = 0; k < 4; ++k)
    size |= std::uint32_t{static_cast<unsigned char>(bytes[bytes.size() - 4 + k])} << (8 * k);
  return size;
}

[[noreturn]] void refuse_gzip(z_stream& zs, const std::string& where, const std::string& why) {
  inflateEnd(&zs);
  throw Error(where, why);
}

std::string gunzip(const std::string& bytes, const std::string& where) {
  z_stream zs{};
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK)
    throw Error(where, "zlib initialisation failed", Error::Kind::internal);
  const std::size_t ratio_limit = std::max(kInflationRatioAppliesPast, bytes.size() * kMaxInflationRatio);
  const std::size_t limit = std::min(kMaxInflatedBytes, ratio_limit);
  std::string out;
  out.resize(std::clamp(stated_inflated_size(bytes), std::size_t{1} << 16, limit));
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  int rc = Z_OK;
  std::size_t produced = 0;
  while (rc != Z_STREAM_END) {
    if (produced == out.size()) {
      if (out.size() >= kMaxInflatedBytes)
        refuse_gzip(zs, where,
                    "decompresses to more than the limit of " + std::to_string(kMaxInflatedBytes >> 20) +
                        " MiB (a gzip bomb?)");
      if (out.size() >= ratio_limit)
        refuse_gzip(zs, where,
                    "decompresses to more than " + std::to_string(kMaxInflationRatio) +
                        " times its size (a gzip bomb?); gunzip it first if it is a real mesh");
      out.resize(std::min(out.size() * 2, limit));
    }
    zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
    zs.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - produced, 1u << 30));
    rc = inflate(&zs, Z_NO_FLUSH);
    produced = static_cast<std::size_t>(reinterpret_cast<char*>(zs.next_out) - out.data());
    if (rc == Z_STREAM_END) break;
    if (rc == Z_BUF_ERROR && zs.avail_in == 0) refuse_gzip(zs, where, "gzip stream is truncated");
    if (rc != Z_OK && rc != Z_BUF_ERROR)
      refuse_gzip(zs, where,
                  std::string("gzip data is corrupt (") + (zs.msg ? zs.msg : "inflate failed") + ")");
  }
  inflateEnd(&zs);
  out.resize(produced);
  if (out.empty()) throw Error(where, "decompresses to an empty file");
  return out;
}

// The format's extension without its dot, lower case, through a trailing .gz.
std::string format_name(const std::string& path) {
  const std::string ext = format_extension(path);
  return ext.empty() ? ext : ext.substr(1);
}

void validate(const Mesh& mesh, const std::string& where) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(where, "vertex " + std::to_string(i) + " has a non-finite (NaN or inf) coordinate");
  }
  const auto nv = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[f][k] >= nv)
        throw Error(where, "face " + std::to_string(f) + " has out-of-range vertex index " +
                               std::to_string(mesh.triangles[f][k]));
  if (mesh.triangles.empty()) throw Error(where, "holds no triangles");
}

}  // namespace

namespace detail {
std::string gunzip_bytes(const std::string& bytes, const std::string& where) {
  return is_gzip(bytes) ? gunzip(bytes, where) : bytes;
}
}  // namespace detail

Mesh load_mesh(const std::string& path) {
  if (path.rfind("builtin:", 0) == 0) {
    Mesh mesh = make_builtin(path);
    mesh.source = path;
    mesh.parts = parts_of(mesh, part_stem(path));
    return mesh;
  }
  return load_mesh_from_memory(read_file_bytes(path, "a mesh file"), path);
}

Mesh load_meshes(const std::vector<std::string>& paths) {
  if (paths.empty()) throw Error::in_field("mesh", "no mesh given");
  std::vector<Mesh> meshes;
  for (const std::string& path : paths) meshes.push_back(load_mesh(path));
  return merge_meshes(std::move(meshes));
}

Mesh load_mesh_from_memory(std::string bytes, const std::string& path) {
  if (bytes.empty()) throw Error(path, "file is empty");
  if (is_gzip(bytes)) bytes = gunzip(bytes, path);
  std::string ext = format_name(path);
  // Sniff the two formats with a magic word, so a misnamed file still reads.
  if (bytes.rfind("ply", 0) == 0) ext = "ply";
  Mesh mesh;
  if (ext == "ply") {
    mesh = detail::read_ply(bytes, path);
  } else if (ext == "off") {
    mesh = detail::read_off(bytes, path);
  } else if (ext == "obj") {
    mesh = detail::read_obj(bytes, path);
  } else if (ext.empty()) {
    throw Error(path, "no file extension to tell the format by (use .obj, .ply, .off, .stl, .gltf or .glb)");
  } else {
    mesh = detail::read_with_assimp(bytes, ext, path);
  }
  validate(mesh, path);
  mesh.source = path;
  if (mesh.parts.empty()) mesh.parts = parts_of(mesh, part_stem(path));  // PLY, OFF: the file is one part
  return mesh;
}

}  // namespace airbrush
