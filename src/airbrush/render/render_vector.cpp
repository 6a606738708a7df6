#include "airbrush/render/render_vector.h"

#include "airbrush/vector/shading_regions.h"

namespace airbrush {

VectorDrawing render_vector_drawing(Renderer& renderer, FrameSettings frame, const VectorOptions& options) {
  const bool regions = options.shading == VectorShading::fills || options.shading == VectorShading::tones;
  frame.method = LineMethod::strokes;
  frame.part_ids = frame.part_ids || regions;
  frame.strokes_as_vectors = true;
  frame.keep_hidden_strokes = options.hidden;
  const Image picture = renderer.render(frame);
  const Camera& cam = frame.camera;
  const float depth_reference = -(cam.view * glm::vec4(renderer.bounds().center, 1.0f)).z;
  std::vector<std::string> names;
  for (const MeshPart& part : renderer.topology().parts) names.push_back(part.name);
  VectorDrawing drawing =
      make_vector_drawing(renderer.view_strokes(), renderer.styles(), renderer.style_of_part(), names,
                          depth_reference, cam.width, cam.height, options, &picture);
  if (regions) {
    const std::vector<std::uint32_t> parts = renderer.part_ids();
    // A look's background is in the picture wherever no part is: the drawing gets it as a rectangle.
    for (std::size_t i = 0; i < parts.size() && i < picture.pixels.size(); ++i)
      if (parts[i] == 0) {
        if (picture.pixels[i].w >= 1.0f) drawing.background = glm::vec3(picture.pixels[i]);
        break;
      }
    std::vector<std::uint32_t> labels = figure_regions(picture, parts, renderer.view_strokes());
    if (options.shading == VectorShading::tones) labels = tone_bands(picture, labels, options.tone_levels);
    drawing.regions = shading_region_layer(picture, labels, vector_shading_name(options.shading));
    drawing.regions->soften = options.soften_pixels;
  }
  return drawing;
}

}  // namespace airbrush
