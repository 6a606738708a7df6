// Reader for STL, glTF/GLB and the other formats assimp knows, from memory: one part per mesh a scene node
// holds (a glTF primitive), named by the node's path and carrying its material's name.
//
// No assimp post-processing step runs but validation: TriangulateProcess aborts the process on some malformed
// input, so polygons are fan-triangulated here instead.
#include <assimp/GltfMaterial.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <filesystem>
#include <map>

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
// A material's base color: its factor and texture (glTF's baseColor; the diffuse color and texture of other
// formats). An embedded texture's bytes are kept; another's path, resolved against the mesh's folder.
struct BaseColor {
  glm::vec4 factor{1.0f};
  int texture = -1;
};
using Surfaces = std::map<std::uint32_t, BaseColor>;  // by part (PartedFaces keeps their order)

BaseColor base_color_of(const aiScene& scene, const aiMaterial& material, Mesh& mesh,
                        const std::string& folder) {
  BaseColor out;
  aiColor4D c;
  if (material.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
      material.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
    out.factor = {c.r, c.g, c.b, c.a};
  aiString path;
  if (material.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
      material.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS)
    return out;
  MeshTexture texture;
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(path.C_Str())) {
    if (embedded->mHeight != 0) return out;  // raw texels: not what glTF or GLB embed
    texture.bytes.assign(reinterpret_cast<const char*>(embedded->pcData), embedded->mWidth);
  } else {
    const std::filesystem::path p(path.C_Str());
    texture.path =
        p.is_absolute() || folder.empty() ? p.string() : (std::filesystem::path(folder) / p).string();
  }
  for (std::size_t i = 0; i < mesh.textures.size(); ++i)
    if (mesh.textures[i] == texture) return out.texture = static_cast<int>(i), out;
  mesh.textures.push_back(std::move(texture));
  out.texture = static_cast<int>(mesh.textures.size()) - 1;
  return out;
}

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const std::string& path,
                 bool root, Mesh& mesh, PartedFaces& faces, Surfaces& surfaces, const std::string& folder) {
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
    if (material) surfaces[part] = base_color_of(scene, *material, mesh, folder);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < src.mNumVertices; ++v) {
      const aiVector3D p = transform * src.mVertices[v];
      mesh.positions.push_back({p.x, p.y, p.z});
    }
    // COLOR_0 and TEXCOORD_0, where any mesh has them (the others get white and (0, 0)).
    if (src.HasVertexColors(0) || !mesh.colors.empty()) {
      mesh.colors.resize(base, glm::vec4(1.0f));
      for (unsigned v = 0; v < src.mNumVertices; ++v) {
        const aiColor4D c = src.HasVertexColors(0) ? src.mColors[0][v] : aiColor4D(1, 1, 1, 1);
        mesh.colors.push_back({c.r, c.g, c.b, c.a});
      }
    }
    if (src.HasTextureCoords(0) || !mesh.uvs.empty()) {
      mesh.uvs.resize(base, glm::vec2(0.0f));
      for (unsigned v = 0; v < src.mNumVertices; ++v) {
        const aiVector3D t = src.HasTextureCoords(0) ? src.mTextureCoords[0][v] : aiVector3D(0, 1, 0);
        mesh.uvs.push_back({t.x, 1.0f - t.y});  // assimp turns glTF's v (down) up; back to down
      }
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
    append_node(scene, *node.mChildren[c], transform, here, false, mesh, faces, surfaces, folder);
}

}  // namespace

const aiScene& import_with_assimp(Assimp::Importer& importer, std::string_view bytes,
                                  const std::string& extension, const std::string& where) {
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
  return *scene;
}

Mesh read_with_assimp(std::string_view bytes, const std::string& extension, const std::string& where) {
  Assimp::Importer importer;
  const aiScene* scene = &import_with_assimp(importer, bytes, extension, where);
  Mesh mesh;
  PartedFaces faces;
  Surfaces surfaces;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), "", true, mesh, faces, surfaces,
              std::filesystem::path(where).parent_path().string());
  faces.finish(mesh, part_stem(where));
  if (!mesh.colors.empty()) mesh.colors.resize(mesh.positions.size(), glm::vec4(1.0f));
  if (!mesh.uvs.empty()) mesh.uvs.resize(mesh.positions.size(), glm::vec2(0.0f));
  for (const auto& [part, color] : surfaces)
    mesh.parts[part].base_color = color.factor, mesh.parts[part].base_color_texture = color.texture;
  return mesh;
}

}  // namespace airbrush::detail
