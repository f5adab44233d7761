#pragma once
// The two stages of a run (paper section 3.1): (1) geostatic settling with damping, walls fixed;
// (2) release (the gate lifts or is removed) and the free run to the end time. Observers see the
// state, read-only, at every output time. A run can be checkpointed at set simulated times and
// stopped on request, and continued from a checkpoint with the same arithmetic (checkpoint.hpp).
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "solver/scenario/binary_stream.hpp"
#include "solver/scenario/column_metrics.hpp"
#include "solver/scenario/scene_builder.hpp"
#include "solver/sph/simulation.hpp"

namespace mesosph::scenario {

template <int Dim>
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_output(const sph::Simulation<Dim>& sim, const ColumnMetrics& metrics) = 0;
  // After every step of stage 2, and once at its start (t = 0): for observers that sample at their
  // own times. Must be cheap when it has nothing to do.
  virtual void on_step(const sph::Simulation<Dim>& sim) { (void)sim; }

  // Checkpoints. An observer with state for its future outputs names it (state_key, unique among
  // the observers of a run) and saves it; restore_state puts it back and rewrites what the
  // observer has published so that the files on disk match the checkpoint's step again (later
  // rows and frames are dropped: the resumed run writes them anew). publish() brings the files on
  // disk up to date, at each checkpoint.
  virtual std::string state_key() const { return {}; }
  virtual void save_state(BinaryWriter& out) const { (void)out; }
  virtual void restore_state(BinaryReader& in) { (void)in; }
  virtual void publish() {}
};

struct RunProgress {
  double time = 0.0;  // s since release (negative while settling)
  double end_time = 0.0;
  std::uint64_t steps = 0;
  double dt = 0.0;
  bool settling = false;
};

// Share of contributing meso-structures over all particles (1 for a material without an RVE).
template <int Dim>
double mean_active_fraction(const sph::Simulation<Dim>& sim);

enum class RunStage : std::uint8_t { settling, released };

// The run loop's own bookkeeping between two steps. With the simulation's, the material's and the
// observers' states it is all a checkpoint holds.
struct RunLoopState {
  RunStage stage = RunStage::settling;
  double next_output = 0.0;  // s after release
  double last_moving = 0.0;  // last time the kinetic energy was above the rest threshold
  std::uint64_t settling_steps = 0;
  double settling_residual = 0.0;
  double closest_pair = 1.0;  // smallest over the outputs so far (RunResult::closest_pair)
  std::string clumping;       // RunResult::clumping
  ColumnMetrics last_output;  // the metrics of the latest output
};

// How a run is checkpointed and stopped; the default runs straight to the end.
template <int Dim>
struct RunControl {
  // s of simulated time since the start of settling: a checkpoint after the first step at or past
  // each multiple of it. 0: only when stopped.
  double checkpoint_interval = 0.0;
  // Writes a checkpoint of the state after the current step (the observers are up to date).
  std::function<void(const sph::Simulation<Dim>&, const RunLoopState&)> checkpoint;
  // Set from elsewhere (a signal handler): the run writes a checkpoint after the current step
  // and returns with RunResult::interrupted.
  const std::atomic<bool>* stop = nullptr;
  // Continue from this state (the simulation, material and observers already restored) instead
  // of starting the settling stage.
  const RunLoopState* resume = nullptr;
};

struct RunResult {
  std::string status = "completed";  // or the reason the run stopped
  bool unstable = false;
  bool interrupted = false;    // stopped on request after a checkpoint
  bool ended_at_rest = false;  // case.stop_at_rest ended it before end_time
  ColumnMetrics final_metrics;
  double time_to_rest = -1.0;      // s after release; < 0: not at rest by the end
  double settling_residual = 0.0;  // kinetic energy / (M g Hi) at the end of stage 1
  std::uint64_t steps = 0;
  std::uint64_t settling_steps = 0;
  double wall_time_s = 0.0;
  double particle_steps_per_s = 0.0;
  double failure_surface_angle_deg = 0.0;
  std::size_t particles = 0;
  double closest_pair = 1.0;  // smallest particle distance / dx over the outputs
  std::string clumping;       // first output below sph.clumping_limit ("" when none)
  sph::StepTimings timings;
};

// When a lifted gate's bottom clears the column's initial top (s after release): column_height /
// gate_speed; 0 for a removed gate or none.
double gate_clear_time(const CaseConfig& config, bool has_gate);

// Whether case.stop_at_rest = `hold` ends the run at `time`: still (the kinetic energy below the
// rest threshold) since `last_moving`, and not counted before `gate_clear`, so that a column
// standing behind the rising gate is not taken for a deposit. hold = 0: never.
bool rest_held(double time, double last_moving, double gate_clear, double hold);

template <int Dim>
RunResult run_case(const CaseConfig& config, sph::Simulation<Dim>& sim,
                   const BuiltScene<Dim>& built, const std::vector<RunObserver<Dim>*>& observers,
                   const std::function<void(const RunProgress&)>& progress = {},
                   const RunControl<Dim>& control = {});

// Damping (1/s) that critically damps the column's fundamental vertical mode: 2 omega_1 with
// omega_1 = pi c / (2 Hi) for a column fixed at its base and free at its top.
double critical_settling_damping(const CaseConfig& config, double wave_speed);

}  // namespace mesosph::scenario
