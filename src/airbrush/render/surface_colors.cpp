#include "airbrush/render/internal/surface_colors.h"

#include <algorithm>

#include "airbrush/core/error.h"
#include "airbrush/core/parallel.h"
#include "airbrush/image/image_io.h"

namespace airbrush {
namespace {

constexpr int kMaxTextureSide = 2048;  // each base color texture is resampled to the largest, at most this

// The mesh's textures, decoded, all resampled to one size (the largest, capped) for one array texture.
std::vector<Image> decoded_textures(const MeshTopology& t, const std::vector<bool>& used,
                                    const std::string& where) {
  std::vector<Image> out(t.textures.size());
  int w = 1, h = 1;
  for (std::size_t i = 0; i < t.textures.size(); ++i) {
    if (!used[i]) continue;
    const MeshTexture& m = t.textures[i];
    out[i] = m.bytes.empty() ? read_image(m.path)
                             : decode_image(m.bytes, where + ": texture " + std::to_string(i));
    w = std::max(w, std::min(out[i].width, kMaxTextureSide));
    h = std::max(h, std::min(out[i].height, kMaxTextureSide));
  }
  for (Image& image : out) {
    if (image.empty() || (image.width == w && image.height == h)) continue;
    Image resized(w, h);
    parallel_for(0, h, [&](int y) {
      for (int x = 0; x < w; ++x)
        resized.at(x, y) = image.sample_uv({(x + 0.5f) / float(w), (y + 0.5f) / float(h)});
    });
    image = std::move(resized);
  }
  return out;
}

template <class T>
void upload(GlBuffer& buffer, GLuint location, const std::vector<T>& data, GLint components) {
  buffer = GlBuffer::make();
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(T), data.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(location);
}

// The decoded textures as the layers of one array texture (image i at layer[i], -1: unused), repeated and
// mipmapped; one empty layer when there are none.
GlTexture upload_textures(const std::vector<Image>& images, const std::vector<int>& layer, int layers) {
  GlTexture array = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D_ARRAY, array);
  int w = 1, h = 1;
  for (const Image& image : images)
    if (!image.empty()) w = image.width, h = image.height;
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA16F, w, h, std::max(layers, 1), 0, GL_RGBA, GL_FLOAT, nullptr);
  for (std::size_t i = 0; i < images.size(); ++i)
    if (layer[i] >= 0)
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, layer[i], w, h, 1, GL_RGBA, GL_FLOAT,
                      images[i].pixels.data());
  if (layers) glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, layers ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return array;
}

}  // namespace

SurfaceColorBuffers::SurfaceColorBuffers(const MeshTopology& t,
                                         const std::vector<SurfaceColor::Source>& source_of_part,
                                         const std::string& mesh_name) {
  using Source = SurfaceColor::Source;
  bool wants_vertex = false, has_texture = false, wants_texture = false;
  std::vector<bool> used(t.textures.size(), false);
  for (std::size_t p = 0; p < t.parts.size(); ++p) {
    const Source s = p < source_of_part.size() ? source_of_part[p] : Source::none;
    wants_vertex |= s == Source::vertex;
    wants_texture |= s == Source::texture;
    const int tex = t.parts[p].base_color_texture;
    if (s == Source::texture && tex >= 0 && tex < int(used.size()) && !t.corner_uvs.empty())
      used[tex] = true, has_texture = true;
  }
  if (wants_vertex && t.corner_colors.empty())
    throw Error(mesh_name, "the look's color is \"vertex\", but the mesh has no vertex colors");
  if (wants_texture && !has_texture && t.corner_colors.empty() &&
      std::all_of(t.parts.begin(), t.parts.end(),
                  [](const MeshPart& p) { return p.base_color == glm::vec4(1.0f); }))
    throw Error(mesh_name,
                "the look's color is \"texture\", but the mesh has no base color texture (with "
                "texture coordinates), base color or vertex colors");
  const std::vector<Image> images = decoded_textures(t, used, mesh_name);
  std::vector<int> layer(t.textures.size(), -1);
  int layers = 0;
  for (std::size_t i = 0; i < images.size(); ++i)
    if (!images[i].empty()) layer[i] = layers++;

  corners_ = 3 * t.face_count();
  std::vector<glm::vec3> positions(corners_), normals(corners_), texture(corners_, glm::vec3(0, 0, -1));
  std::vector<std::uint32_t> parts(corners_);
  std::vector<glm::vec4> colors(corners_, glm::vec4(1.0f));
  for (std::size_t p = 0; p < t.parts.size(); ++p) {
    const MeshPart& part = t.parts[p];
    const Source s = p < source_of_part.size() ? source_of_part[p] : Source::none;
    const int tex = part.base_color_texture >= 0 && part.base_color_texture < int(layer.size())
                        ? layer[part.base_color_texture]
                        : -1;
    parallel_for(part.first_face, part.end_face(), [&](std::uint32_t f) {
      for (int k = 0; k < 3; ++k) {
        const std::size_t c = 3 * std::size_t(f) + k;
        const std::uint32_t v = t.triangles[f][k];
        positions[c] = t.positions[v], normals[c] = t.vertex_normals[v], parts[c] = std::uint32_t(p);
        if (s == Source::none) continue;
        if (!t.corner_colors.empty()) colors[c] = t.corner_colors[c];
        if (s != Source::texture) continue;
        colors[c] *= part.base_color;
        if (tex >= 0) texture[c] = glm::vec3(t.corner_uvs[c], float(tex));
      }
    });
  }
  vao_ = GlVertexArray::make();
  glBindVertexArray(vao_);
  upload(positions_, 0, positions, 3);
  upload(normals_, 1, normals, 3);
  parts_ = GlBuffer::make();
  glBindBuffer(GL_ARRAY_BUFFER, parts_);
  glBufferData(GL_ARRAY_BUFFER, parts.size() * sizeof(std::uint32_t), parts.data(), GL_STATIC_DRAW);
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, 0, nullptr);
  glEnableVertexAttribArray(2);
  upload(colors_, 3, colors, 4);
  upload(textures_, 4, texture, 3);
  glBindVertexArray(0);

  texture_array_ = upload_textures(images, layer, layers);
}

void SurfaceColorBuffers::draw(const GlProgram& program) const {
  glActiveTexture(GL_TEXTURE5);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_array_);
  glUniform1i(program.uniform("u_textures"), 5);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(corners_));
  glBindVertexArray(0);
}

}  // namespace airbrush
