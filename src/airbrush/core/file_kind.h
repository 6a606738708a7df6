// What a file is, by its name: the one rule for extensions that loading, saving, batch folders and the
// studio's open, recent-files and drag-and-drop all follow.
#pragma once

#include <string>

namespace airbrush {

/// `text` with ASCII letters in lower case.
std::string lower_case(std::string text);

/// The extension of `path`, lower case, with its dot (".png"); "" for none.
std::string lower_extension(const std::string& path);

/// The extension of the format inside: lower_extension, looking through one trailing ".gz"
/// ("head.PLY.gz" is ".ply").
std::string format_extension(const std::string& path);

enum class FileKind { mesh, image, look, unknown };

/// What the user most likely means by opening `path`: a look (.json), an image (.png, .jpg, .jpeg, .exr: a
/// painting or a map), a mesh (.obj, .ply, .off, .stl, .gltf, .glb, each optionally .gz), or unknown.
FileKind file_kind(const std::string& path);

}  // namespace airbrush
