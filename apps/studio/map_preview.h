// MapPreview: the lit-sphere map the studio shows and draws with, rebuilt when what it is made from
// changes, with the preview texture the panels show it by. The palette and image sources build as any
// look's do (build_map); the regions source builds from the capture being edited (the document's
// triangles on the open painting), which no look file holds until it is saved.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "airbrush/look/look.h"
#include "airbrush/render/portrait.h"
#include "airbrush/shading/regions.h"
#include "airbrush/shading/regions_builder.h"
#include "painting.h"
#include "preview_texture.h"

namespace airbrush::studio {

class MapPreview {
 public:
  /// Makes the map `look`'s (its map_inputs; for the regions source `regions` on `painting`), unless it is
  /// already. A source with nothing to build from yet (an image source with no image, a capture with no
  /// painting or no triangles) gives a neutral grey map. Throws Error for a map that cannot be built (the map
  /// is then the neutral one, and the same inputs are not tried again).
  void update(const Look& look, const std::vector<Region>& regions, const Painting& painting);
  /// Builds anew on the next update, whatever it is given.
  void invalidate() { made_from_.reset(); }

  const SphereMap& map() const { return map_; }
  /// The map as the portraits take it: uploaded once a version.
  GivenMap given() const { return {map_, version_}; }
  /// Its first layer (the diffuse of a two-layer map), and the specular layer of a two-layer map.
  const PreviewTexture& texture() const { return texture_; }
  const PreviewTexture* specular_texture() const {
    return map_.layers() == MapLayers::diffuse_specular ? &specular_texture_ : nullptr;
  }

 private:
  struct Inputs {
    Look look;  ///< map_inputs
    std::vector<Region> regions;
    std::string painting;
    bool operator==(const Inputs&) const = default;
  };
  void build(const Look& look, const std::vector<Region>& regions, const Painting& painting);

  SphereMap map_;
  std::uint64_t version_ = 0;  ///< counts the rebuilds, so the portraits upload each map once
  std::optional<Inputs> made_from_;
  RegionsBuilder
      regions_builder_;  ///< keeps its buffers: rebuilding while a triangle is dragged allocates nothing
  PreviewTexture texture_, specular_texture_;
};

}  // namespace airbrush::studio
