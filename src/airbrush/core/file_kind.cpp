#include "airbrush/core/file_kind.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace airbrush {

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string lower_extension(const std::string& path) {
  return lower_case(std::filesystem::path(path).extension().string());
}

std::string format_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".gz") return ext;
  return lower_extension(std::filesystem::path(path).stem().string());
}

FileKind file_kind(const std::string& path) {
  const std::string plain = lower_extension(path), inner = format_extension(path);
  if (plain == ".json") return FileKind::look;
  if (plain == ".png" || plain == ".jpg" || plain == ".jpeg" || plain == ".exr") return FileKind::image;
  for (const char* mesh : {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"})
    if (inner == mesh) return FileKind::mesh;
  return FileKind::unknown;
}

}  // namespace airbrush
