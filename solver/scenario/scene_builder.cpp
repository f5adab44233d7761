#include "solver/scenario/scene_builder.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "solver/material/drucker_prager.hpp"
#include "solver/material/linear_elastic.hpp"
#include "solver/material/rve_material.hpp"
#include "solver/material/tait_fluid.hpp"
#include "solver/scenario/case_error.hpp"
#include "solver/scenario/column_lattice.hpp"

namespace mesosph::scenario {

std::shared_ptr<material::Material> make_material(const MaterialConfig& config) {
  switch (config.model) {
    case MaterialModel::tait_fluid:
      return std::make_shared<material::TaitFluid>(config.fluid);
    case MaterialModel::linear_elastic:
      return std::make_shared<material::LinearElastic>(config.solid.elastic);
    case MaterialModel::drucker_prager:
      return std::make_shared<material::DruckerPrager>(config.solid);
    case MaterialModel::rve:
      return std::make_shared<material::RveMaterial>(config.rve);
  }
  return nullptr;
}

double lateral_ratio(const CaseConfig& config) {
  if (config.initial_stress.lateral_ratio >= 0.0) return config.initial_stress.lateral_ratio;
  switch (config.material.model) {
    case MaterialModel::tait_fluid:
      return 1.0;
    case MaterialModel::linear_elastic: {
      const double nu = config.material.solid.elastic.poisson_ratio;
      return nu / (1.0 - nu);
    }
    case MaterialModel::drucker_prager:
      return 1.0 - std::sin(config.material.solid.friction_angle_deg * std::numbers::pi / 180.0);
    case MaterialModel::rve:
      // Isotropic: confining an RVE along a K0 path from isotropic opens the meso-structures
      // whose lateral extension exceeds their overlap (about 30 % at K0 = 0.445, 52 orientations),
      // before the column has moved. The oedometric K0 stays available as a case value.
      return 1.0;
  }
  return 1.0;
}

namespace {

template <int Dim>
int add_wall(sph::Scene<Dim>& scene, const std::string& name, sph::Vec<Dim> normal,
             sph::Vec<Dim> origin, sph::WallFriction friction, double mu) {
  sph::Wall<Dim> w;
  w.name = name;
  w.normal = normal;
  w.origin = origin;
  w.friction = friction;
  w.friction_coefficient = mu;
  scene.walls.push_back(w);
  return static_cast<int>(scene.walls.size()) - 1;
}

// Fills the box [lo, hi) with wall particles on the lattice of spacing dx, centred in cells.
template <int Dim>
void fill_wall_box(sph::Scene<Dim>& scene, int wall, const sph::Vec<Dim>& lo,
                   const sph::Vec<Dim>& hi, double dx) {
  std::array<int, 3> n{1, 1, 1};
  for (int d = 0; d < Dim; ++d)
    n[d] = std::max(0, static_cast<int>(std::lround((hi[d] - lo[d]) / dx)));
  auto& w = scene.wall_particles;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        sph::Vec<Dim> x;
        x[0] = lo[0] + (i + 0.5) * dx;
        x[1] = lo[1] + (j + 0.5) * dx;
        if constexpr (Dim == 3) x[2] = lo[2] + (k + 0.5) * dx;
        w.position.push_back(x);
        w.wall.push_back(wall);
      }
}

}  // namespace

template <int Dim>
BuiltScene<Dim> build_scene(const CaseConfig& config) {
  BuiltScene<Dim> built;
  auto& scene = built.scene;
  const auto& g = config.geometry;
  const double dx = config.sph.spacing;
  scene.sph = config.sph;
  scene.material = make_material(config.material);
  const double rho0 = scene.material->reference_density();

  // Gravity, tilted by the incline angle so that the floor stays the plane y = 0.
  const double tilt = config.floor.incline_deg * std::numbers::pi / 180.0;
  scene.gravity = sph::Vec<Dim>::Zero();
  scene.gravity[0] = config.gravity * std::sin(tilt);
  scene.gravity[1] = -config.gravity * std::cos(tilt);

  // Material lattice: cell-centred, so the column faces lie exactly at the walls.
  const ColumnLattice lattice = column_lattice(config, Dim);
  const int nx = lattice.nx, ny = lattice.ny, nz = lattice.nz;
  const double height = lattice.height;
  const double width = lattice.width;
  auto& p = scene.particles;
  p.resize(static_cast<std::size_t>(nx) * ny * nz);
  built.lateral_ratio = lateral_ratio(config);
  const double volume = std::pow(dx, Dim);
  const double g_normal = config.gravity * std::cos(tilt);
  // An irregular start (stress tests): each particle moved by up to lattice_jitter dx per axis.
  std::mt19937_64 jitter_rng(g.jitter_seed);
  std::uniform_real_distribution<double> jitter(-g.lattice_jitter * dx, g.lattice_jitter * dx);
  std::size_t idx = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++idx) {
        sph::Vec<Dim> x;
        x[0] = g.column_offset + (i + 0.5) * dx;
        x[1] = (j + 0.5) * dx;
        if constexpr (Dim == 3) x[2] = (k + 0.5) * dx;
        if (g.lattice_jitter > 0.0)
          for (int d = 0; d < Dim; ++d) x[d] += jitter(jitter_rng);
        p.position[idx] = x;
        p.initial_position[idx] = x;
        p.id[idx] = static_cast<std::int64_t>(idx);
        // Geostatic stress from the weight of the material above (tension-positive).
        const double sigma_v = -rho0 * g_normal * (height - x[1]);
        sph::Mat3 s = sph::Mat3::Zero();
        s(0, 0) = built.lateral_ratio * sigma_v;
        s(1, 1) = sigma_v;
        s(2, 2) = built.lateral_ratio * sigma_v;
        if (scene.material->is_fluid()) s = sigma_v * sph::Mat3::Identity();
        p.stress[idx] = s;
        p.density[idx] = scene.material->is_fluid() ? scene.material->wall_density(s) : rho0;
        p.mass[idx] = p.density[idx] * volume;
      }
  try {
    scene.material->initialise(p.stress);
  } catch (const std::invalid_argument& e) {
    // An initial stress the material cannot carry (a 3D-H RVE confined beyond its strength) is
    // the case's fault: name the key that set it.
    throw CaseError(
        config.file.string(),
        config.initial_stress.lateral_ratio >= 0.0 ? "initial_stress.lateral_ratio" : "material",
        e.what());
  }

  // Walls: enough layers of dummy particles to fill the kernel support.
  const int layers = static_cast<int>(std::ceil(2.0 * config.sph.smoothing_length() / dx));
  built.wall_layers = layers;
  const double t = layers * dx;
  const double x_lo = -t;
  const double x_hi = g.tank_length + t;
  const double top = g.tank_height;
  auto vec = [](double a, double b, double c) {
    sph::Vec<Dim> v;
    v[0] = a;
    v[1] = b;
    if constexpr (Dim == 3) v[2] = c;
    return v;
  };
  sph::WallFriction floor_law = sph::WallFriction::frictionless;
  if (config.floor.condition == FloorCondition::no_slip) floor_law = sph::WallFriction::no_slip;
  if (config.floor.condition == FloorCondition::coulomb && config.floor.friction > 0.0)
    floor_law = sph::WallFriction::coulomb;
  const int floor =
      add_wall(scene, "floor", vec(0, 1, 0), vec(0, 0, 0), floor_law, config.floor.friction);
  fill_wall_box(scene, floor, vec(x_lo, -t, 0), vec(x_hi, 0, width), dx);
  if (g.back_wall) {
    const int w = add_wall(scene, "back_wall", vec(1, 0, 0), vec(0, 0, 0),
                           sph::WallFriction::frictionless, 0.0);
    fill_wall_box(scene, w, vec(-t, 0, 0), vec(0, top, width), dx);
  }
  if (g.right_wall) {
    const int w = add_wall(scene, "right_wall", vec(-1, 0, 0), vec(g.tank_length, 0, 0),
                           sph::WallFriction::frictionless, 0.0);
    fill_wall_box(scene, w, vec(g.tank_length, 0, 0), vec(g.tank_length + t, top, width), dx);
  }
  if (g.gate != GateMode::none) {
    const double x0 = g.column_offset + lattice.length;
    built.gate_wall =
        add_wall(scene, "gate", vec(-1, 0, 0), vec(x0, 0, 0), sph::WallFriction::frictionless, 0.0);
    fill_wall_box(scene, built.gate_wall, vec(x0, 0, 0), vec(x0 + t, height + t, width), dx);
  }
  if constexpr (Dim == 3) {
    const int front = add_wall(scene, "side_wall_front", vec(0, 0, 1), vec(0, 0, 0),
                               sph::WallFriction::frictionless, 0.0);
    fill_wall_box(scene, front, vec(x_lo, -t, -t), vec(x_hi, top, 0), dx);
    const int back = add_wall(scene, "side_wall_back", vec(0, 0, -1), vec(0, 0, width),
                              sph::WallFriction::frictionless, 0.0);
    fill_wall_box(scene, back, vec(x_lo, -t, width), vec(x_hi, top, width + t), dx);
  }
  scene.wall_particles.volume = volume;

  // A particle outside this box has left the domain: through the floor, off its end, or flown away.
  const double margin = 2.0 * config.sph.smoothing_length();
  scene.domain_min = vec(x_lo - margin, -t, -t);
  scene.domain_max = vec(x_hi + margin, std::max(top, 2.0 * height) + margin, width + t);
  if constexpr (Dim == 2) (void)width;
  return built;
}

template BuiltScene<2> build_scene<2>(const CaseConfig&);
template BuiltScene<3> build_scene<3>(const CaseConfig&);

}  // namespace mesosph::scenario
