#pragma once
// SPH particle storage: one array per field (structure of arrays), indexed by particle.
#include <cstdint>
#include <vector>

#include "solver/sph/vector_types.hpp"

namespace mesosph::sph {

template <int Dim>
struct ParticleSet {
  // Kinematics.
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> initial_position;
  std::vector<Vec<Dim>> velocity;
  std::vector<Vec<Dim>> acceleration;
  // Mass and its balance (Eq. 5, first line).
  std::vector<double> mass;
  std::vector<double> density;
  std::vector<double> density_rate;
  // Tension-positive Cauchy stress, 3x3 also in plane strain (sigma_zz is carried).
  std::vector<Mat3> stress;
  // Spatial velocity gradient L = grad v, and the deformation gradient F (dF/dt = L F).
  std::vector<Mat<Dim>> velocity_gradient;
  std::vector<Mat<Dim>> deformation_gradient;
  // Frame the material lives in: R of F under Green-Naghdi (kept so that each step decomposes only
  // the mid-step and the new F), the spin integrated over the particle's history under Jaumann.
  std::vector<Mat3> material_frame;
  // Push of Coulomb walls on the particle, per unit mass, averaged over a few wave periods.
  std::vector<double> wall_normal_acceleration;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> material_id;

  std::size_t size() const { return position.size(); }

  void resize(std::size_t n) {
    position.resize(n, Vec<Dim>::Zero());
    initial_position.resize(n, Vec<Dim>::Zero());
    velocity.resize(n, Vec<Dim>::Zero());
    acceleration.resize(n, Vec<Dim>::Zero());
    mass.resize(n, 0.0);
    density.resize(n, 0.0);
    density_rate.resize(n, 0.0);
    stress.resize(n, Mat3::Zero());
    velocity_gradient.resize(n, Mat<Dim>::Zero());
    deformation_gradient.resize(n, Mat<Dim>::Identity());
    material_frame.resize(n, Mat3::Identity());
    wall_normal_acceleration.resize(n, 0.0);
    id.resize(n, 0);
    material_id.resize(n, 0);
  }
};

}  // namespace mesosph::sph
