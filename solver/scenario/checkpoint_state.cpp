#include "solver/scenario/checkpoint_state.hpp"

#include <stdexcept>

#include "solver/material/rve_material.hpp"
#include "solver/scenario/binary_stream.hpp"

namespace mesosph::scenario {
namespace {

// Material state kinds.
constexpr std::uint8_t kStateless = 0;
constexpr std::uint8_t kRve = 1;

template <class V>
void read_same_size(BinaryReader& r, V& values, std::size_t expected, const char* name) {
  if constexpr (std::is_arithmetic_v<typename V::value_type>)
    r.numbers(values);
  else
    r.matrices(values);
  if (values.size() != expected)
    r.fail(std::string(name) + " has " + std::to_string(values.size()) + " entries, the scene " +
           std::to_string(expected));
}

void write_energy(BinaryWriter& w, const sph::EnergyState& e) {
  w.f64(e.kinetic);
  w.f64(e.potential);
}

sph::EnergyState read_energy(BinaryReader& r) {
  sph::EnergyState e;
  e.kinetic = r.f64();
  e.potential = r.f64();
  return e;
}

void write_metrics(BinaryWriter& w, const ColumnMetrics& m) {
  for (double v : {m.t, m.t_norm, m.front_x, m.height, m.L_norm, m.H_norm, m.kinetic_energy,
                   m.active_fraction, m.closest_pair})
    w.f64(v);
  w.u64(m.step);
  for (double v : {m.dt, m.T, m.Z, m.eta, m.block_displacement, m.block_velocity, m.bulk_front_x,
                   m.L_bulk_norm, m.stress_free_fraction})
    w.f64(v);
}

ColumnMetrics read_metrics(BinaryReader& r) {
  ColumnMetrics m;
  for (double* v : {&m.t, &m.t_norm, &m.front_x, &m.height, &m.L_norm, &m.H_norm, &m.kinetic_energy,
                    &m.active_fraction, &m.closest_pair})
    *v = r.f64();
  m.step = r.u64();
  for (double* v : {&m.dt, &m.T, &m.Z, &m.eta, &m.block_displacement, &m.block_velocity,
                    &m.bulk_front_x, &m.L_bulk_norm, &m.stress_free_fraction})
    *v = r.f64();
  return m;
}

}  // namespace

template <int Dim>
std::string encode_simulation(const sph::Simulation<Dim>& sim) {
  BinaryWriter w;
  const std::size_t n = sim.scene().particles.size(), m = sim.scene().wall_particles.size();
  w.reserve(1024 + 8 * (n * (5 * Dim + 2 * Dim * Dim + 2 * 9 + 6) + m * (2 * Dim + 11)));
  const sph::LoopState s = sim.loop_state();
  w.f64(s.time);
  w.f64(s.last_dt);
  w.f64(s.damping);
  w.u64(s.steps);
  w.f64(s.energy_budget);
  w.f64(s.initial_potential);
  write_energy(w, s.last_energy);
  for (double t : {s.timings.neighbour_search, s.timings.interactions, s.timings.stress_update,
                   s.timings.integration})
    w.f64(t);

  const auto& p = sim.scene().particles;
  w.matrices(p.position);
  w.matrices(p.initial_position);
  w.matrices(p.velocity);
  w.matrices(p.acceleration);
  w.numbers(p.mass);
  w.numbers(p.density);
  w.numbers(p.density_rate);
  w.matrices(p.stress);
  w.matrices(p.velocity_gradient);
  w.matrices(p.deformation_gradient);
  w.matrices(p.material_frame);
  w.numbers(p.wall_normal_acceleration);
  w.numbers(p.id);
  w.numbers(p.material_id);

  const auto& walls = sim.scene().walls;
  w.u64(walls.size());
  for (const auto& wall : walls) {
    w.text(wall.name);
    w.matrix(wall.origin);
    w.matrix(wall.velocity);
    w.boolean(wall.active);
  }
  const auto& wp = sim.scene().wall_particles;
  w.matrices(wp.position);
  w.numbers(wp.wall);
  w.f64(wp.volume);
  w.matrices(wp.stress);
  w.matrices(wp.velocity);
  w.numbers(wp.density);
  w.numbers(wp.wetted);
  // The material's positions at its last neighbour search: the Verlet candidates follow from
  // them (empty before the first search).
  const auto searched = sim.searched_positions();
  w.matrices(std::vector<sph::Vec<Dim>>(searched.begin(), searched.end()));
  return w.take();
}

template <int Dim>
void restore_simulation(sph::Simulation<Dim>& sim, std::string_view bytes,
                        const std::string& file) {
  BinaryReader r(bytes, file, "section simulation");
  sph::LoopState s;
  s.time = r.f64();
  s.last_dt = r.f64();
  s.damping = r.f64();
  s.steps = r.u64();
  s.energy_budget = r.f64();
  s.initial_potential = r.f64();
  s.last_energy = read_energy(r);
  for (double* t : {&s.timings.neighbour_search, &s.timings.interactions, &s.timings.stress_update,
                    &s.timings.integration})
    *t = r.f64();

  // Read into copies first: a bad section leaves the simulation as it was.
  auto& scene = sim.mutable_scene();
  sph::ParticleSet<Dim> p;
  const std::size_t n = scene.particles.size();
  read_same_size(r, p.position, n, "position");
  read_same_size(r, p.initial_position, n, "initial_position");
  read_same_size(r, p.velocity, n, "velocity");
  read_same_size(r, p.acceleration, n, "acceleration");
  read_same_size(r, p.mass, n, "mass");
  read_same_size(r, p.density, n, "density");
  read_same_size(r, p.density_rate, n, "density_rate");
  read_same_size(r, p.stress, n, "stress");
  read_same_size(r, p.velocity_gradient, n, "velocity_gradient");
  read_same_size(r, p.deformation_gradient, n, "deformation_gradient");
  read_same_size(r, p.material_frame, n, "material_frame");
  read_same_size(r, p.wall_normal_acceleration, n, "wall_normal_acceleration");
  read_same_size(r, p.id, n, "id");
  read_same_size(r, p.material_id, n, "material_id");

  auto walls = scene.walls;
  r.expect_count(walls.size(), "walls");
  for (auto& wall : walls) {
    const std::string name = r.text();
    if (name != wall.name) r.fail("wall '" + name + "' where the scene has '" + wall.name + "'");
    r.matrix(wall.origin);
    r.matrix(wall.velocity);
    wall.active = r.boolean();
  }
  sph::WallParticles<Dim> wp;
  const std::size_t m = scene.wall_particles.size();
  read_same_size(r, wp.position, m, "wall particle position");
  read_same_size(r, wp.wall, m, "wall particle wall");
  wp.volume = r.f64();
  read_same_size(r, wp.stress, m, "wall particle stress");
  read_same_size(r, wp.velocity, m, "wall particle velocity");
  read_same_size(r, wp.density, m, "wall particle density");
  read_same_size(r, wp.wetted, m, "wall particle wetted");
  std::vector<sph::Vec<Dim>> searched;
  r.matrices(searched);
  if (!searched.empty() && searched.size() != n)
    r.fail("searched positions have " + std::to_string(searched.size()) + " entries, the scene " +
           std::to_string(n));
  r.finish();

  scene.particles = std::move(p);
  scene.walls = std::move(walls);
  scene.wall_particles = std::move(wp);
  sim.restore_loop_state(s);
  sim.restore_searched_positions(std::move(searched));
}

std::string encode_material(const material::Material& material) {
  BinaryWriter w;
  const auto* rve = dynamic_cast<const material::RveMaterial*>(&material);
  if (!rve) {
    w.u8(kStateless);
    return w.take();
  }
  std::size_t size = 64 + 128 * rve->particles();
  for (std::size_t i = 0; i < rve->particles(); ++i) size += 8 * rve->state(i).fields.size();
  w.reserve(size);
  w.u8(kRve);
  w.u64(rve->particles());
  w.u32(static_cast<std::uint32_t>(rve->model().orientations().size()));
  for (std::size_t i = 0; i < rve->particles(); ++i) {
    const micro::RveState& s = rve->state(i);
    w.u32(static_cast<std::uint32_t>(s.count));
    w.u32(static_cast<std::uint32_t>(s.stride));
    w.numbers(s.fields);
    for (double v : s.stress_compression) w.f64(v);
    w.f64(s.mean_volume);
    w.f64(s.active_fraction);
    w.f64(s.volumetric_strain);
    w.u32(static_cast<std::uint32_t>(s.blocks.size()));
    for (const micro::BlockWait& b : s.blocks) {
      for (double v : b.pending) w.f64(v);
      w.f64(b.volume);
      w.f64(b.free_strain);
    }
  }
  w.matrices(rve->pending_strains());
  w.u64(rve->updates());
  w.u64(rve->deferred_updates());
  w.u64(rve->block_updates());
  w.u64(rve->block_waits());
  return w.take();
}

void restore_material(material::Material& material, std::string_view bytes, const std::string& file,
                      std::uint32_t /*version: all readable ones hold the same section*/) {
  BinaryReader r(bytes, file, "section material");
  auto* rve = dynamic_cast<material::RveMaterial*>(&material);
  const std::uint8_t kind = r.u8();
  if (kind != (rve ? kRve : kStateless))
    r.fail(std::string("holds the state of ") + (kind == kRve ? "a 3d-h material" : "a material") +
           " but the case's material is " + material.name());
  if (!rve) return r.finish();
  const std::uint64_t n = r.u64();
  if (n != rve->particles())
    r.fail(std::to_string(n) + " RVEs, the scene has " + std::to_string(rve->particles()));
  const std::uint32_t orientations = r.u32();
  if (static_cast<int>(orientations) != rve->model().orientations().size())
    r.fail(std::to_string(orientations) + " meso-structures per RVE, the case " +
           std::to_string(rve->model().orientations().size()));
  std::vector<micro::RveState> states(n);
  for (auto& s : states) {
    s.count = static_cast<int>(r.u32());
    s.stride = static_cast<int>(r.u32());
    r.numbers(s.fields);
    for (double& v : s.stress_compression) v = r.f64();
    s.mean_volume = r.f64();
    s.active_fraction = r.f64();
    s.volumetric_strain = r.f64();
    const std::uint32_t blocks = r.u32();
    if (blocks > static_cast<std::uint32_t>(s.stride))
      r.fail(std::to_string(blocks) + " waiting blocks in an RVE of " + std::to_string(s.stride) +
             " meso-structures");
    s.blocks.resize(blocks);
    for (micro::BlockWait& b : s.blocks) {
      for (double& v : b.pending) v = r.f64();
      b.volume = r.f64();
      b.free_strain = r.f64();
    }
  }
  std::vector<material::Mat3> pending;
  read_same_size(r, pending, n, "pending strain");
  const std::uint64_t updates = r.u64();
  const std::uint64_t deferred = r.u64();
  const std::uint64_t block_updates = r.u64();
  const std::uint64_t block_waits = r.u64();
  r.finish();
  try {
    rve->restore(std::move(states), std::move(pending), updates, deferred, block_updates,
                 block_waits);
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
}

std::string encode_loop_state(const RunLoopState& state) {
  BinaryWriter w;
  w.u8(static_cast<std::uint8_t>(state.stage));
  w.f64(state.next_output);
  w.f64(state.last_moving);
  w.u64(state.settling_steps);
  w.f64(state.settling_residual);
  w.f64(state.closest_pair);
  w.text(state.clumping);
  write_metrics(w, state.last_output);
  return w.take();
}

RunLoopState decode_loop_state(std::string_view bytes, const std::string& file) {
  BinaryReader r(bytes, file, "section run loop");
  RunLoopState s;
  const std::uint8_t stage = r.u8();
  if (stage > static_cast<std::uint8_t>(RunStage::released))
    r.fail("stage " + std::to_string(stage));
  s.stage = static_cast<RunStage>(stage);
  s.next_output = r.f64();
  s.last_moving = r.f64();
  s.settling_steps = r.u64();
  s.settling_residual = r.f64();
  s.closest_pair = r.f64();
  s.clumping = r.text();
  s.last_output = read_metrics(r);
  r.finish();
  return s;
}

template std::string encode_simulation<2>(const sph::Simulation<2>&);
template std::string encode_simulation<3>(const sph::Simulation<3>&);
template void restore_simulation<2>(sph::Simulation<2>&, std::string_view, const std::string&);
template void restore_simulation<3>(sph::Simulation<3>&, std::string_view, const std::string&);

}  // namespace mesosph::scenario
