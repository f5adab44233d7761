#include "solver/scenario/meso_probes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "solver/material/rve_material.hpp"
#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/case_error.hpp"

namespace mesosph::scenario {
namespace {

template <int Dim>
const material::RveMaterial* rve_of(const sph::Simulation<Dim>& sim) {
  return dynamic_cast<const material::RveMaterial*>(sim.scene().material.get());
}

}  // namespace

template <int Dim>
MesoProbeRecorder<Dim>::MesoProbeRecorder(const CaseConfig& config, const sph::Simulation<Dim>& sim,
                                          std::filesystem::path directory)
    : directory_(std::move(directory)), labels_(config.probes.labels), times_(config.probes.times) {
  if (!rve_of(sim))
    throw CaseError(config.file.string(), "probes",
                    "meso probes need material.model = \"3d-h\" (an RVE per particle)");
  const auto& p = sim.scene().particles;
  probes_csv_ = "label,particle_id,x,y,z\n";
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    const auto& target = config.probes.positions[k];
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < p.size(); ++i) {
      double d2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double delta = p.initial_position[i][d] - target[static_cast<std::size_t>(d)];
        d2 += delta * delta;
      }
      if (d2 < best_distance) best_distance = d2, best = i;
    }
    particles_.push_back(best);
    const auto& x = p.initial_position[best];
    char line[256];
    std::snprintf(line, sizeof line, "%s,%lld,%.9g,%.9g,%.9g\n", labels_[k].c_str(),
                  static_cast<long long>(p.id[best]), x[0], x[1], Dim == 3 ? x[Dim - 1] : 0.0);
    probes_csv_ += line;
    rows_.push_back(
        "t,phi_deg,sigma_n_pa,sigma_t_pa,mean_sigma_n_pa,mean_sigma_t_pa,active_fraction\n");
  }
}

template <int Dim>
void MesoProbeRecorder<Dim>::on_step(const sph::Simulation<Dim>& sim) {
  // Each probe time is taken at the first step that reaches it, and published at once: a long
  // run's profiles can be plotted (`mesosph meso DIR`) before it ends.
  const std::size_t before = recorded_;
  while (recorded_ < times_.size() && sim.time() >= times_[recorded_] - 1e-12) record(sim);
  if (recorded_ > before) finish();
}

template <int Dim>
void MesoProbeRecorder<Dim>::record(const sph::Simulation<Dim>& sim) {
  const material::RveMaterial& rve = *rve_of(sim);
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const micro::PhiProfile profile = rve.model().phi_profile(rve.state(particles_[k]));
    const std::size_t nodes = profile.phi.size();
    // Nodes in ascending phi over [0, 180]: the hemisphere, then its mirror image.
    std::vector<std::size_t> order(nodes);
    for (std::size_t i = 0; i < nodes; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return profile.phi[a] < profile.phi[b]; });
    auto row = [&](double phi_deg, std::size_t i) {
      char line[256];
      std::snprintf(line, sizeof line, "%.9g,%.9g,%.12g,%.12g,%.12g,%.12g,%.9g\n", sim.time(),
                    phi_deg, profile.sigma_n[i], profile.sigma_t[i], profile.mean_sigma_n[i],
                    profile.mean_sigma_t[i], profile.active_fraction[i]);
      rows_[k] += line;
    };
    for (std::size_t i : order) row(profile.phi[i] * 180.0 / std::numbers::pi, i);
    for (auto it = order.rbegin(); it != order.rend(); ++it)
      row(180.0 - profile.phi[*it] * 180.0 / std::numbers::pi, *it);
  }
  ++recorded_;
}

template <int Dim>
void MesoProbeRecorder<Dim>::finish() const {
  std::filesystem::create_directories(directory_);
  write_file_atomically(directory_ / "probes.csv", probes_csv_);
  for (std::size_t k = 0; k < labels_.size(); ++k)
    write_file_atomically(directory_ / (labels_[k] + ".csv"), rows_[k]);
}

template <int Dim>
void MesoProbeRecorder<Dim>::save_state(BinaryWriter& out) const {
  out.u64(particles_.size());
  for (std::size_t i : particles_) out.u64(i);
  out.u64(recorded_);
  for (const auto& rows : rows_) out.text(rows);
}

template <int Dim>
void MesoProbeRecorder<Dim>::restore_state(BinaryReader& in) {
  in.expect_count(particles_.size(), "probes");
  for (std::size_t i : particles_)
    if (in.u64() != i) in.fail("probes other particles than the case picks");
  const std::uint64_t recorded = in.u64();
  if (recorded > times_.size())
    in.fail(std::to_string(recorded) + " probe times recorded, the case has " +
            std::to_string(times_.size()));
  std::vector<std::string> rows(rows_.size());
  for (auto& r : rows) r = in.text();
  recorded_ = recorded;
  rows_ = std::move(rows);
  finish();
}

template class MesoProbeRecorder<2>;
template class MesoProbeRecorder<3>;

}  // namespace mesosph::scenario
