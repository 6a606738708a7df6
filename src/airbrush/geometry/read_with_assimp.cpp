// Reader for STL, glTF/GLB and the other formats assimp knows, from memory: one part per mesh a scene node
// holds (a glTF primitive), named by the node's path and carrying its material's name.
//
// No assimp post-processing step runs but validation: TriangulateProcess aborts the process on some malformed
// input, so polygons are fan-triangulated here instead.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "airbrush/core/error.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/mesh_parts.h"

namespace airbrush::detail {
namespace {

// The node's path, "Armature/Body": the names of the nodes from the top down, unnamed ones left out, and the
// root's where assimp made it up (a glTF scene of several top nodes gets a "ROOT"; an STL a "<STL_BINARY>").
std::string child_path(const std::string& parent, const aiNode& node, bool root) {
  const std::string name = node.mName.C_Str();
  if (name.empty() || (root && (name == "ROOT" || name.front() == '<'))) return parent;
  return parent.empty() ? name : parent + "/" + name;
}

// Every mesh the node and its children hold, each placed by its node's transform: one part per mesh (a glTF
// primitive) per node that holds it, so an instanced mesh is a part for each instance.
void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const std::string& path,
                 bool root, Mesh& mesh, PartedFaces& faces) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  const std::string here = child_path(path, node, root);
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& src = *scene.mMeshes[node.mMeshes[m]];
    const aiMaterial* material =
        src.mMaterialIndex < scene.mNumMaterials ? scene.mMaterials[src.mMaterialIndex] : nullptr;
    std::string material_name = material ? material->GetName().C_Str() : "";
    if (material_name == AI_DEFAULT_MATERIAL_NAME) material_name.clear();
    // A mesh on the root itself (an STL, a PLY through assimp) is named by its own name, if any.
    const std::string name = here.empty() ? std::string(src.mName.C_Str()) : here;
    const std::uint32_t part = faces.part(name, material_name);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < src.mNumVertices; ++v) {
      const aiVector3D p = transform * src.mVertices[v];
      mesh.positions.push_back({p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < src.mNumFaces; ++f) {
      const aiFace& face = src.mFaces[f];
      if (face.mNumIndices < 3) {
        ++mesh.skipped_primitives;
        continue;
      }
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
        faces.add({base + face.mIndices[0], base + face.mIndices[k], base + face.mIndices[k + 1]}, part);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    append_node(scene, *node.mChildren[c], transform, here, false, mesh, faces);
}

}  // namespace

Mesh read_with_assimp(std::string_view bytes, const std::string& extension, const std::string& where) {
  Assimp::Importer importer;
  if (!importer.IsExtensionSupported("." + extension))
    throw Error(where,
                "unsupported mesh format '." + extension + "' (use .obj, .ply, .off, .stl, .gltf or .glb)");
  if (extension == "gltf" || extension == "glb") check_gltf(bytes, extension == "glb", where);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                     aiProcess_ValidateDataStructure, extension.c_str());
  if (!scene) {
    std::string message = importer.GetErrorString();
    if (message.empty()) message = "not a readable " + extension + " file";
    // assimp names a file read from memory by a placeholder of its own.
    for (std::size_t at; (at = message.find("$$$___magic___$$$." + extension)) != std::string::npos;)
      message.replace(at, 18 + extension.size(), "the file");
    throw Error(where, message.substr(0, message.find('\n')));
  }
  if (!scene->mRootNode) throw Error(where, "file holds no scene");
  Mesh mesh;
  PartedFaces faces;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), "", true, mesh, faces);
  faces.finish(mesh, part_stem(where));
  return mesh;
}

}  // namespace airbrush::detail
