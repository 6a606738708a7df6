// mesh_parts: what a mesh's parts are and how they are chosen. A part is a run of faces (MeshPart); loaders
// collect faces part by part (PartedFaces), several files become one figure (merge_meshes), and the parts a
// picture keeps are chosen by shell globs on their names or materials (PartFilter).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

/// The parts of `mesh`: its own, or, for a mesh made in code, one part of every face named `name`.
std::vector<MeshPart> parts_of(const Mesh& mesh, const std::string& name = "mesh");

/// The index of the part that holds face `face` (parts tile the faces in order, as MeshPart says).
std::size_t part_of_face(const std::vector<MeshPart>& parts, std::uint32_t face);

/// Faces gathered part by part in any order, as a file lists them: each face goes to the part of its
/// (name, material); finish() sorts the faces by part (stably, parts in order of first use) into `mesh`.
class PartedFaces {
 public:
  /// The part of `name` and `material`, made on first use; returns its index.
  std::uint32_t part(const std::string& name, const std::string& material);
  void add(const glm::uvec3& triangle, std::uint32_t part);
  /// Puts the faces into mesh.triangles sorted by part and fills mesh.parts. A name that several
  /// materials share names each part "name/material"; an empty name becomes `unnamed`.
  void finish(Mesh& mesh, const std::string& unnamed);

 private:
  struct Key {
    std::string name, material;
  };
  std::vector<Key> keys_;
  std::vector<glm::uvec3> faces_;
  std::vector<std::uint32_t> face_part_;
};

/// The file's stem as a part's name: "eyes" for "/x/eyes.obj" or "eyes.ply.gz", "head" for
/// "builtin:head:64".
std::string part_stem(const std::string& path);

/// One figure of several meshes: their vertices and faces one after another, each part's name under its
/// mesh's stem ("eyes/L_eye"; a mesh of one part named by its stem keeps that alone). Stems that two meshes
/// share are told apart by their full file names.
Mesh merge_meshes(std::vector<Mesh> meshes);

/// Which parts a picture keeps: with `keep` globs, only the parts one of them matches; then without those
/// the `hide` globs match. A glob is a shell pattern (fnmatch: *, ?, [...]) matched against a part's name
/// or its material.
struct PartFilter {
  std::vector<std::string> keep, hide;
  bool empty() const { return keep.empty() && hide.empty(); }
  bool operator==(const PartFilter&) const = default;
};

/// Whether `glob` matches `part`'s name or material.
bool part_matches(const MeshPart& part, const std::string& glob);

/// Comma-separated globs ("joint-*,helper-*") as a list; empty items are dropped.
std::vector<std::string> split_globs(const std::string& text);

/// Which of `parts` `filter` keeps. Throws Error::in_field("parts" or "hide") naming a glob that matches no
/// part at all ("'helpr-*' matches no part"), and Error::in_field("parts") where nothing would be left.
std::vector<bool> kept_parts(const std::vector<MeshPart>& parts, const PartFilter& filter);

/// `mesh` with only the faces of the parts `keep` marks (and the parts' ranges moved to match) and the
/// vertices they use.
Mesh with_parts(const Mesh& mesh, const std::vector<bool>& keep);

}  // namespace airbrush
