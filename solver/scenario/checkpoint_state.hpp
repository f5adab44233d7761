#pragma once
// The solver's state as checkpoint sections: the simulation (every particle field, the walls and
// their dummy particles, the loop's time, step, dt, damping and energy guard), the material (the
// 3D-H RVE of every particle with the lazy rule's deferred strain and its counters; the other
// materials keep no state between steps) and the run loop's bookkeeping. Restoring checks every
// count against the scene built from the case, so a checkpoint of another scene is refused.
#include <string>
#include <string_view>

#include "solver/material/material.hpp"
#include "solver/scenario/case_run.hpp"
#include "solver/scenario/checkpoint_file.hpp"
#include "solver/sph/simulation.hpp"

namespace mesosph::scenario {

template <int Dim>
std::string encode_simulation(const sph::Simulation<Dim>& sim);
// `sim` is the simulation of a freshly built scene of the same case. Throws CheckpointError
// naming `file`.
template <int Dim>
void restore_simulation(sph::Simulation<Dim>& sim, std::string_view bytes, const std::string& file);

std::string encode_material(const material::Material& material);
// `version`: the file's format (checkpoint_format_version or an older one it still reads).
void restore_material(material::Material& material, std::string_view bytes, const std::string& file,
                      std::uint32_t version = checkpoint_format_version);

std::string encode_loop_state(const RunLoopState& state);
RunLoopState decode_loop_state(std::string_view bytes, const std::string& file);

}  // namespace mesosph::scenario
