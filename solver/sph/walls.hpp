#pragma once
// Dummy wall particles (Adami, Hu & Adams 2012, extended to the full stress tensor): layers of
// fixed particles behind each wall whose stress and velocity are extrapolated from the material
// each step. Every wall but a no-slip one is free-slip in the SPH sums (its stress is mirrored, so
// it carries no shear traction); a Coulomb wall adds, on the layer of particles touching it, a
// friction force limited by mu times the normal force their stress exerts on it.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/sph/vector_types.hpp"

namespace mesosph::sph {

// frictionless: free slip; coulomb: free slip plus a Coulomb friction force; no_slip: the material
// sticks (Adami et al. 2012: the dummy velocity is 2 v_wall - v, the shear stress is transmitted).
enum class WallFriction { frictionless, coulomb, no_slip };

template <int Dim>
struct Wall {
  std::string name;  // "floor", "back_wall", "gate", "right_wall", "side_wall_front", ...
  Vec<Dim> normal;   // unit normal pointing into the material
  Vec<Dim> origin = Vec<Dim>::Zero();  // a point of the wall's surface plane
  WallFriction friction = WallFriction::frictionless;
  double friction_coefficient = 0.0;     // mu, Coulomb walls only
  Vec<Dim> velocity = Vec<Dim>::Zero();  // current velocity (the gate moves once released)
  bool active = true;                    // a removed gate stops interacting
};

template <int Dim>
struct WallParticles {
  std::vector<Vec<Dim>> position;
  std::vector<std::int32_t> wall;  // index into the scene's walls
  double volume = 0.0;             // spacing^Dim, the same for all
  // Extrapolated state, refreshed each step.
  std::vector<Mat3> stress;
  std::vector<Vec<Dim>> velocity;
  std::vector<double> density;
  std::vector<std::uint8_t> wetted;  // 0: no material within the kernel support

  std::size_t size() const { return position.size(); }
  void resize_state() {
    stress.assign(size(), Mat3::Zero());
    velocity.assign(size(), Vec<Dim>::Zero());
    density.assign(size(), 0.0);
    wetted.assign(size(), 0);
  }
};

}  // namespace mesosph::sph
