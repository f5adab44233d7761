#pragma once
// What the paper and the validation references measure on a column: run-out and height
// (Lube 2005, paper Fig. 16), normalised time (paper section 3.3), Martin & Moyce's T and Z.
#include <cstdint>

#include "solver/scenario/case_config.hpp"
#include "solver/sph/particle_set.hpp"

namespace mesosph::scenario {

struct ColumnMetrics {
  double t = 0.0;        // s since release
  double t_norm = 0.0;   // [t] = t / sqrt(Hi / g)
  double front_x = 0.0;  // leading edge: the farthest particle's far side, m from x = 0
  double height = 0.0;   // top of the deposit, m
  double L_norm = 0.0;   // [L] = (Lf - Li) / Li
  double H_norm = 0.0;   // [H] = Hf / Li
  // The front of the bulk: the far side of the particle at which, counted from the back wall,
  // bulk_mass_fraction of the mass is reached. The few particles thrown ahead of the deposit
  // are not counted.
  double bulk_front_x = 0.0;    // m from x = 0
  double L_bulk_norm = 0.0;     // its [L], measured as L_norm is
  double kinetic_energy = 0.0;  // J (per metre of thickness in plane strain)
  double active_fraction = 1.0;
  // Share of the mass in particles that carry no stress at all (every component zero): RVEs with
  // no meso-structure in contact, a granular gas.
  double stress_free_fraction = 0.0;
  double closest_pair = 0.0;  // smallest material-particle distance / dx (clumping: << 1)
  std::uint64_t step = 0;
  double dt = 0.0;
  // Dam break (Martin & Moyce 1952): T = t sqrt(2 g / a), Z = front / a, eta = residual height /
  // 2a.
  double T = 0.0, Z = 0.0, eta = 0.0;
  // Block on an incline: mean displacement and velocity along the slope.
  double block_displacement = 0.0, block_velocity = 0.0;
};

// The share of the mass behind the bulk's front.
inline constexpr double bulk_mass_fraction = 0.99;

template <int Dim>
ColumnMetrics measure_column(const CaseConfig& config, const sph::ParticleSet<Dim>& particles,
                             double t);

// Angle (degrees from horizontal) of the failure surface separating particles that moved more
// than `threshold` from those that did not, fitted through the unmoved block's outer edge.
template <int Dim>
double failure_surface_angle_deg(const CaseConfig& config, const sph::ParticleSet<Dim>& particles,
                                 double threshold);

}  // namespace mesosph::scenario
