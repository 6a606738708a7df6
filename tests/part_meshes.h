// Meshes of several parts written by the tests: a sphere crossing a plane (OBJ groups), two spheres side
// by side, and a glTF scene that instances one mesh in two nodes.
#pragma once

#include <string>

namespace airbrush::test {

/// A unit sphere at the origin (group "sphere", `bands` bands) and a 3 x 3 square in the plane z = plane_z
/// (group "plane"): they cross on the circle of radius sqrt(1 - plane_z^2) at that height.
std::string sphere_and_plane_obj(float plane_z = 0.3f, int bands = 64);

/// Two unit spheres at x = -1.5 and x = +1.5, groups "left" (material "Red") and "right" (material "Blue").
std::string two_spheres_obj(int bands = 32);

/// A glTF (JSON, its buffer embedded as base64) whose mesh (a unit cube, material "Skin") is placed by two
/// nodes under a root node "Figure": "Left" translated by (-2, 0, 0) and "Right" by (+2, 0, 0) and scaled
/// by 0.5.
std::string instanced_cube_gltf();

}  // namespace airbrush::test
