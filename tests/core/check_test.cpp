// AIRBRUSH_DCHECK: a broken invariant aborts, naming the condition, where checks are compiled in.
#include <gtest/gtest.h>

#include "airbrush/core/check.h"
#include "airbrush/geometry/procedural.h"
#include "airbrush/image/image.h"
#include "airbrush/lines/line_search.h"

namespace airbrush {
namespace {

TEST(Check, ABrokenInvariantAbortsNamingTheCondition) {
#ifndef AIRBRUSH_DEBUG_CHECKS
  GTEST_SKIP() << "checks are compiled out of this (release) build; the sanitizer build runs this";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  Image image(2, 2);
  EXPECT_DEATH(image.at(2, 0), "internal check failed: x >= 0 && y >= 0 && x < width && y < height");
  // A hierarchy searched with another mesh than the one it was built over.
  const MeshTopology sphere = build_topology(make_sphere(16)), cube = build_topology(make_cube());
  const LineHierarchy h(sphere);
  EXPECT_DEATH(LineSearch(cube, &h), "hierarchy->built_for");
#endif
}

}  // namespace
}  // namespace airbrush
