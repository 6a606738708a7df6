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
  return make_vector_drawing(renderer.view_strokes(), renderer.style(), depth_reference, cam.width,
                             cam.height, options, &picture, embed_shading);
}

}  // namespace airbrush
