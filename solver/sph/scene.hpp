#pragma once
// Everything the SPH solver advances: material particles, dummy wall particles and their walls,
// the material, gravity and the box a particle must not leave.
#include <memory>
#include <vector>

#include "solver/material/material.hpp"
#include "solver/sph/particle_set.hpp"
#include "solver/sph/sph_parameters.hpp"
#include "solver/sph/walls.hpp"

namespace mesosph::sph {

template <int Dim>
struct Scene {
  ParticleSet<Dim> particles;
  WallParticles<Dim> wall_particles;
  std::vector<Wall<Dim>> walls;
  std::shared_ptr<material::Material> material;
  SphParameters sph;
  Vec<Dim> gravity = Vec<Dim>::Zero();
  Vec<Dim> domain_min = Vec<Dim>::Zero();
  Vec<Dim> domain_max = Vec<Dim>::Zero();
};

}  // namespace mesosph::sph
