#pragma once
// Numerical stability stress tests of the multi-scale collapse: each scene is a shipped case with
// overrides that push one thing to its limit (time step, lattice regularity, aspect ratio, run
// length, release, floor, water content, tension at the free surface). A scene passes when it
// either completes with bounded energy and no clumping, or stops cleanly (an InstabilityError
// naming time, particle and cause) where it is expected to.
#include <filesystem>
#include <string>
#include <vector>

namespace mesosph::scenario {

struct StabilityScene {
  std::string name;
  std::string what;                    // one line: what the scene stresses
  std::filesystem::path case_file;     // relative to the cases directory
  std::vector<std::string> overrides;  // section.key=value
  double cfl = 0.0;                    // > 0: a point of the CFL sweep
  bool long_rest = false;              // measure creep over the last two thirds of the run
};

struct StabilityOutcome {
  StabilityScene scene;
  bool completed = false;
  std::string status;  // "completed" or the InstabilityError's message
  double end_t_norm = 0.0, L_norm = 0.0, H_norm = 0.0;
  double max_kinetic = 0.0;    // largest kinetic energy / (M g Hi) over the outputs
  double final_kinetic = 0.0;  // at the end
  double closest_pair = 1.0;   // smallest particle distance / dx over the outputs
  std::string clumping;        // the first clumping report, if any
  double creep_dx = 0.0;       // long rest: front advance over the last two thirds, in dx
  bool finite_outputs = true;  // every output row free of NaN and Inf
  std::uint64_t steps = 0;
  double wall_time_s = 0.0;
};

// The stated bounds of the long rest (to [t] = 30): a deposit at rest must not creep by more than
// half a particle spacing over the run's last two thirds, and must end with less than 1e-3 of
// M g Hi of kinetic energy (measured: 0.089 dx and 1.4e-4, docs/results.md, "Stability stress
// tests").
inline constexpr double kRestCreepBoundDx = 0.5;
inline constexpr double kRestKineticBound = 1e-3;
// Whether a long-rest outcome keeps both bounds (and completed).
inline bool rest_within_bounds(const StabilityOutcome& r) {
  return r.completed && r.creep_dx <= kRestCreepBoundDx && r.final_kinetic <= kRestKineticBound;
}

// The water content at which the capillary water of a virgin meso-structure first overflows both
// bridge limits (Eq. 33): the coalescence limit the suite's wet scene runs at.
double coalescence_water_content(double e0);

// The scenes. quick: a reduced set on the 10 mm lattice that runs in well under a minute per scene
// on one thread; otherwise the full suite (CFL sweep to 3, a = 9, a rest to [t] = 30, ...).
std::vector<StabilityScene> stability_scenes(bool quick, int orientations);

StabilityOutcome run_stability_scene(const StabilityScene& scene,
                                     const std::filesystem::path& cases_dir);

}  // namespace mesosph::scenario
