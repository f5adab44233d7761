#include "solver/scenario/scene_description.hpp"

#include <algorithm>
#include <limits>

#include "solver/scenario/column_lattice.hpp"
#include "solver/scenario/json_writer.hpp"

namespace mesosph::scenario {
namespace {

template <int Dim>
std::vector<double> as3(const sph::Vec<Dim>& v) {
  std::vector<double> out(3, 0.0);
  for (int d = 0; d < Dim; ++d) out[static_cast<std::size_t>(d)] = v[d];
  return out;
}

}  // namespace

template <int Dim>
std::string scene_description_json(const CaseConfig& config, const BuiltScene<Dim>& built) {
  const auto& scene = built.scene;
  std::vector<JsonObject> walls;
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const auto& wall = scene.walls[k];
    // Side walls of the 3D slab lie in the picture's plane: nothing to draw.
    if constexpr (Dim == 3)
      if (std::abs(wall.normal[2]) > 0.5) continue;
    sph::Vec<Dim> lo = sph::Vec<Dim>::Constant(std::numeric_limits<double>::max());
    sph::Vec<Dim> hi = sph::Vec<Dim>::Constant(std::numeric_limits<double>::lowest());
    const auto& w = scene.wall_particles;
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w.wall[i] == static_cast<int>(k)) {
        lo = lo.cwiseMin(w.position[i]);
        hi = hi.cwiseMax(w.position[i]);
      }
    if (lo[0] > hi[0]) continue;
    const double half = 0.5 * config.sph.spacing;
    // The wall's face on the material side: y = origin for the floor, x = origin for the others.
    sph::Vec<Dim> from = wall.origin, to = wall.origin;
    if (std::abs(wall.normal[1]) > 0.5) {
      from[0] = lo[0] - half;
      to[0] = hi[0] + half;
    } else {
      from[1] = std::max(lo[1] - half, 0.0);
      to[1] = hi[1] + half;
    }
    sph::Vec<Dim> velocity = sph::Vec<Dim>::Zero();
    bool removed = false;
    if (static_cast<int>(k) == built.gate_wall) {
      if (config.geometry.gate == GateMode::lift) velocity[1] = config.geometry.gate_speed;
      removed = config.geometry.gate == GateMode::remove;
    }
    JsonObject o;
    o.add("name", wall.name).add("from", as3<Dim>(from)).add("to", as3<Dim>(to));
    o.add("velocity", as3<Dim>(velocity)).add("removed", removed);
    walls.push_back(o);
  }
  const ColumnLattice column = column_lattice(config, Dim);
  JsonObject j;
  j.add("case", config.name)
      .add("dimension", Dim)
      .add("column_length_m", column.length)
      .add("column_height_m", column.height)
      .add("column_offset_m", config.geometry.column_offset)
      .add("column_width_m", column.width)
      .add("gravity_m_s2", config.gravity)
      .add("spacing_m", config.sph.spacing)
      .add("domain_min", as3<Dim>(scene.domain_min))
      .add("domain_max", as3<Dim>(scene.domain_max))
      .add("walls", walls);
  return j.str() + "\n";
}

template std::string scene_description_json<2>(const CaseConfig&, const BuiltScene<2>&);
template std::string scene_description_json<3>(const CaseConfig&, const BuiltScene<3>&);

}  // namespace mesosph::scenario
