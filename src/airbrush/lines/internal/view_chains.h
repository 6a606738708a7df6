// find_view_chains: the first half of build_view_strokes, which needs no depth: the view's feature lines
// found, chained and given their warm weights, in mesh space. Internal to the lines module: the second half
// is detail::emit_all (stroke_emit.h), and FigureStrokeSearch runs the halves apart.
#pragma once

#include <vector>

#include "airbrush/lines/internal/stroke_emit.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush {

/// Appends the chains of `camera`'s view of the mesh `search` searches to `chains`, in
/// build_view_strokes' order, counting them in `stats`; `curvature` as build_view_strokes takes it.
void find_view_chains(const LineSearch& search, const StrokeCamera& camera, const StrokeSettings& settings,
                      const MeshCurvature* curvature, std::vector<detail::MeshStroke>& chains,
                      StrokeStats* stats, ViewStrokeScratch& scratch);

}  // namespace airbrush
