#include "airbrush/render/render_vector.h"

namespace airbrush {

VectorDrawing render_vector_drawing(Renderer& renderer, FrameSettings frame, const VectorOptions& options,
                                    bool embed_shading) {
  frame.method = LineMethod::strokes;
  frame.strokes_as_vectors = true;
  frame.keep_hidden_strokes = options.hidden;
  const Image picture = renderer.render(frame);
  const Camera& cam = frame.camera;
  const float depth_reference = -(cam.view * glm::vec4(renderer.bounds().center, 1.0f)).z;
  std::vector<std::string> names;
  for (const MeshPart& part : renderer.topology().parts) names.push_back(part.name);
  return make_vector_drawing(renderer.view_strokes(), renderer.styles(), renderer.style_of_part(), names,
                             depth_reference, cam.width, cam.height, options, &picture, embed_shading);
}

}  // namespace airbrush
