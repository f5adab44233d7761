#pragma once
// DIR/scene.json, written by `mesosph run`: the column, gravity, particle spacing, domain and the
// walls (segments in the x-y plane at t = 0, each moving at its own velocity for t > 0).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mesosph::viz {

using Vec3 = std::array<double, 3>;

struct SceneWall {
  std::string name;
  Vec3 from{}, to{};  // at t = 0
  Vec3 velocity{};    // m/s, applied for t > 0 (the gate rises)
  bool removed = false;

  // The segment's end points at time t (t <= 0: where it starts).
  std::array<Vec3, 2> at(double t) const;
};

struct SceneDescription {
  std::string case_name;
  int dimension = 2;
  double column_length_m = 0.0;
  double column_height_m = 0.0;
  double column_offset_m = 0.0;  // the column's back face, from the back wall's x = 0
  double gravity_m_s2 = 0.0;
  double spacing_m = 0.0;
  Vec3 domain_min{}, domain_max{};
  std::vector<SceneWall> walls;

  // [t] = t / sqrt(Hi / g), the paper's normalised time.
  double normalised_time(double t) const;
};

// Reads `file`; throws InputError naming the file and the key for anything missing, mistyped or
// out of range (non-positive lengths, spacing or gravity; dimension other than 2 or 3).
SceneDescription read_scene_file(const std::filesystem::path& file);

}  // namespace mesosph::viz
