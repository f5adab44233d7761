#pragma once
// Meso-scale probes (paper section 3.4, Figs. 19-20): the tracked particles A-F record, at the
// probe times, the phi-profiles sigma_n^I(phi) and sigma_t^I(phi) of Eq. 37 of their RVE.
// Only these particles are probed: the meso output costs nothing for the rest of the scene.
//
// meso/probes.csv: label,particle_id,x,y,z (initial positions, m)
// meso/<label>.csv: t,phi_deg,sigma_n_pa,sigma_t_pa,mean_sigma_n_pa,mean_sigma_t_pa,active_fraction
//   one row per (probe time, phi node), phi over [0, 180] deg: the model's hemisphere
//   phi in [0, 90] (n and -n are the same meso-structure) mirrored to phi -> 180 - phi.
#include <filesystem>
#include <string>
#include <vector>

#include "solver/scenario/case_run.hpp"

namespace mesosph::scenario {

template <int Dim>
class MesoProbeRecorder final : public RunObserver<Dim> {
 public:
  // Picks the particle nearest each probe position of `config`. Throws CaseError if the material
  // has no RVE.
  MesoProbeRecorder(const CaseConfig& config, const sph::Simulation<Dim>& sim,
                    std::filesystem::path directory);
  void on_output(const sph::Simulation<Dim>&, const ColumnMetrics&) override {}
  void on_step(const sph::Simulation<Dim>& sim) override;
  // Writes meso/ with what was recorded (atomically, file by file): at each probe time, at each
  // checkpoint and at the end.
  void finish() const;
  // The probed particles, the times recorded and their rows are the state.
  std::string state_key() const override { return "meso_probes"; }
  void save_state(BinaryWriter& out) const override;
  void restore_state(BinaryReader& in) override;
  void publish() override { finish(); }

  const std::vector<std::size_t>& particles() const { return particles_; }
  std::size_t recorded_times() const { return recorded_; }

 private:
  void record(const sph::Simulation<Dim>& sim);

  std::filesystem::path directory_;
  std::vector<std::string> labels_;
  std::vector<std::size_t> particles_;
  std::vector<double> times_;
  std::size_t recorded_ = 0;
  std::string probes_csv_;
  std::vector<std::string> rows_;  // per probe
};

}  // namespace mesosph::scenario
