// Simulation::loop_state and its restore, apart from the step's code: GCC's inlining budget is
// per translation unit, so code added to simulation.cpp can change how its loops compile and,
// through contracted multiply-adds, their last bits.
#include "solver/sph/simulation.hpp"

namespace mesosph::sph {

template <int Dim>
LoopState Simulation<Dim>::loop_state() const {
  return {time_,          last_dt_,           damping_,     steps_,
          energy_budget_, initial_potential_, last_energy_, timings_};
}

template <int Dim>
void Simulation<Dim>::restore_loop_state(const LoopState& state) {
  time_ = state.time;
  last_dt_ = state.last_dt;
  damping_ = state.damping;
  steps_ = state.steps;
  energy_budget_ = state.energy_budget;
  initial_potential_ = state.initial_potential;
  last_energy_ = state.last_energy;
  timings_ = state.timings;
  // The wall particles' wetted flags came back with the scene: the next extrapolation clears
  // those it no longer wets from this list.
  const auto& wetted = scene_.wall_particles.wetted;
  wetted_wall_particles_.clear();
  for (std::size_t k = 0; k < wetted.size(); ++k)
    if (wetted[k]) wetted_wall_particles_.push_back(static_cast<std::uint32_t>(k));
  rebuild_neighbour_lists_next_step();
}

template LoopState Simulation<2>::loop_state() const;
template LoopState Simulation<3>::loop_state() const;
template void Simulation<2>::restore_loop_state(const LoopState&);
template void Simulation<3>::restore_loop_state(const LoopState&);

}  // namespace mesosph::sph
