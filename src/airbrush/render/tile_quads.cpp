#include "airbrush/render/internal/tile_quads.h"

namespace airbrush {

void TileQuads::draw(const std::vector<glm::ivec4>& rectangles, int width, int height) {
  if (rectangles.empty()) return;
  if (!vao_) {
    vao_ = GlVertexArray::make();
    vertices_ = GlBuffer::make();
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glBindVertexArray(0);
  }
  corners_.clear();
  const glm::vec2 to_clip(2.0f / float(width), 2.0f / float(height));
  for (const glm::ivec4& r : rectangles) {
    const glm::vec2 a = glm::vec2(r.x, r.y) * to_clip - 1.0f, b = glm::vec2(r.z, r.w) * to_clip - 1.0f;
    corners_.insert(corners_.end(), {a, {b.x, a.y}, b, a, b, {a.x, b.y}});
  }
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners_.size() * sizeof(glm::vec2)), corners_.data(),
               GL_STREAM_DRAW);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(corners_.size()));
  glBindVertexArray(0);
}

}  // namespace airbrush
