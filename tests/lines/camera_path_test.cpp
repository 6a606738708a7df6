// Camera paths: through every key exactly, smooth between, and strict about what they are given.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/lines/camera_path.h"

namespace airbrush {
namespace {

CameraPath three_keys() {
  return parse_camera_path(nlohmann::json::parse(R"({"keys": [
      {"time": 0, "eye": [0, 0, 5], "target": [0, 0, 0], "fov": 30},
      {"time": 1.5, "eye": [4, 1, 3], "target": [0, 0.2, 0], "up": [0, 1, 0.1], "fov": 20},
      {"time": 2, "eye": [5, 2, -1], "target": [0.1, 0, 0], "fov": 40}]})"),
                           "path.json");
}

TEST(CameraPath, PassesThroughEveryKeyExactly) {
  const CameraPath path = three_keys();
  for (const CameraKey& key : path.keys) {
    const CameraParams c = camera_at(path, key.time, CameraParams{});
    EXPECT_LT(glm::length(*c.eye - key.eye), 1e-5f) << "t " << key.time;
    EXPECT_LT(glm::length(*c.target - *key.target), 1e-5f);
    EXPECT_LT(glm::length(c.up - glm::normalize(key.up)), 1e-5f);
    EXPECT_NEAR(c.fov_degrees, *key.fov_degrees, 1e-4f);
    EXPECT_FALSE(c.view_dir.has_value());
  }
  EXPECT_EQ(path.frame_count(24), 49) << "0 to 2 s at 24 fps, both ends";
  EXPECT_EQ(path.frame_count(4), 9);
}

TEST(CameraPath, MovesSmoothlyThroughAKey) {
  const CameraPath path = three_keys();
  const double h = 1e-3, t = 1.5;
  const glm::vec3 before = (*camera_at(path, t, {}).eye - *camera_at(path, t - h, {}).eye) / float(h);
  const glm::vec3 after = (*camera_at(path, t + h, {}).eye - *camera_at(path, t, {}).eye) / float(h);
  EXPECT_LT(glm::length(after - before), 0.02f * glm::length(before)) << "the velocity does not jump";
  const glm::vec3 end = *camera_at(path, 5.0, {}).eye;
  EXPECT_LT(glm::length(end - path.keys.back().eye), 1e-5f) << "past the end: the last key";
}

TEST(CameraPath, BadPathsNameTheirKey) {
  const auto error_of = [](const std::string& text) {
    try {
      parse_camera_path(nlohmann::json::parse(text), "path.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(R"({"keys": [{"time": 0, "eye": [0,0,5]}]})").find("at least two"), std::string::npos);
  EXPECT_NE(error_of(R"({"keys": [{"time": 1, "eye": [0,0,5]}, {"time": 2, "eye": [1,0,5]}]})")
                .find("keys[0].time"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"keys": [{"time": 0, "eye": [0,0,5]}, {"time": 0, "eye": [1,0,5]}]})")
                .find("keys[1].time: times must increase"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"keys": [{"time": 0, "eye": [0,0,5], "target": [0,0,0]}, {"time": 1, "eye": [1,0,5]}]})")
          .find("keys[1].target"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"keys": [{"time": 0, "eye": [0,0,5], "target": [0,0,5]}, {"time": 1, "eye": [1,0,5], "target": [0,0,0]}]})")
          .find("on its target"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"keys": [{"time": 0, "eye": [0,5,0], "target": [0,0,0]}, {"time": 1, "eye": [1,0,5], "target": [0,0,0]}]})")
          .find("keys[0].up"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"keys": [{"time": 0, "eye": [0,0,5], "lens": 3}, {"time": 1, "eye": [1,0,5]}]})")
                .find("lens"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"keys": [{"time": 0, "eye": [0,0,"x"]}, {"time": 1, "eye": [1,0,5]}]})")
                .find("keys[0].eye"),
            std::string::npos);
}

}  // namespace
}  // namespace airbrush
