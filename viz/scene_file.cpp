#include "viz/scene_file.hpp"

#include <cmath>

#include "viz/input_error.hpp"
#include "viz/json_reader.hpp"

namespace mesosph::viz {
namespace {

Vec3 point(const JsonValue& value) {
  const auto xyz = value.numbers(3);
  return {xyz[0], xyz[1], xyz[2]};
}

double positive(const JsonValue& root, const char* key, const std::filesystem::path& file) {
  const double value = root.at(key).number();
  if (!(value > 0.0))
    throw InputError(file,
                     "'" + std::string(key) + "' must be positive, got " + std::to_string(value));
  return value;
}

}  // namespace

std::array<Vec3, 2> SceneWall::at(double t) const {
  const double moved = std::max(t, 0.0);
  std::array<Vec3, 2> ends{from, to};
  for (auto& end : ends)
    for (int k = 0; k < 3; ++k) end[k] += velocity[k] * moved;
  return ends;
}

double SceneDescription::normalised_time(double t) const {
  return t / std::sqrt(column_height_m / gravity_m_s2);
}

SceneDescription read_scene_file(const std::filesystem::path& file) {
  const JsonValue root = read_json_file(file);
  SceneDescription scene;
  scene.case_name = root.at("case").string();
  const double dimension = root.at("dimension").number();
  if (dimension != 2.0 && dimension != 3.0)
    throw InputError(file, "'dimension' must be 2 or 3, got " + std::to_string(dimension));
  scene.dimension = static_cast<int>(dimension);
  scene.column_length_m = positive(root, "column_length_m", file);
  scene.column_height_m = positive(root, "column_height_m", file);
  // Runs from before the key was written had their columns against the back wall.
  if (root.has("column_offset_m")) {
    scene.column_offset_m = root.at("column_offset_m").number();
    if (!(scene.column_offset_m >= 0.0))
      throw InputError(file, "'column_offset_m' must be zero or positive, got " +
                                 std::to_string(scene.column_offset_m));
  }
  scene.gravity_m_s2 = positive(root, "gravity_m_s2", file);
  scene.spacing_m = positive(root, "spacing_m", file);
  scene.domain_min = point(root.at("domain_min"));
  scene.domain_max = point(root.at("domain_max"));
  for (const JsonValue& item : root.at("walls").elements()) {
    SceneWall wall;
    wall.name = item.at("name").string();
    wall.from = point(item.at("from"));
    wall.to = point(item.at("to"));
    wall.velocity = point(item.at("velocity"));
    wall.removed = item.at("removed").boolean();
    scene.walls.push_back(std::move(wall));
  }
  return scene;
}

}  // namespace mesosph::viz
