#pragma once
// The .vtp fields of a particle frame: velocity, displacement, stress tensor, pressure,
// deviatoric stress, von Mises q, density, particle id, material id.
#include <filesystem>
#include <memory>

#include "solver/scenario/case_run.hpp"

namespace mesosph::app {

template <int Dim>
std::unique_ptr<scenario::RunObserver<Dim>> make_particle_writer(const std::filesystem::path& dir);

}  // namespace mesosph::app
