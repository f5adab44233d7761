#pragma once
// Numerical parameters of the SPH discretisation, read from a case file's [sph] table.

namespace mesosph::sph {

enum class StressRate { green_naghdi, jaumann };
// The Green-Naghdi step's mid-step rotation, which pulls the strain increment back into the
// material frame (Eq. 36 leaves its discretisation open). Both are second order in dt and differ
// by O(dt^2):
//   polar_of_mid_f: R of the polar decomposition of (F_old + F_new) / 2;
//   half_way:       the rotation half-way from the old R to the new one on the shortest path,
//                   which spares one polar decomposition per particle and step in 3D.
enum class MidStepRotation { polar_of_mid_f, half_way };

// The continuity equation's SPH form.
//   mass:   d rho_i / dt = sum_j m_j v_ij . grad_i W_ij            (Eq. 5 as printed)
//   volume: d rho_i / dt = rho_i sum_j (m_j / rho_j) v_ij . grad_i W_ij = -rho_i tr(L_i)
// They agree while neighbouring densities are equal. Where a particle is less dense than its
// neighbours, the mass form makes d ln rho_i / dt larger than the divergence by rho_j / rho_i: a
// dilating particle at a flow's edge then loses density faster the less it has, down to a tiny
// fraction of rho_0 (measured: 0.5 kg/m^3 in a tall granular column), where the 1 / rho_i of the
// momentum sum throws it out. The volume form takes the divergence the stress update sees.
enum class ContinuityForm { mass, volume };

// The density of a solid's dummy wall particles. Their momentum terms do not depend on it
// (m_j / rho_j = V_wall), but the mass form of the continuity equation weighs each neighbour by
// its mass m_j = rho_j V_wall.
//   material:   the material's reference density (a fluid: its equation of state at the
//               extrapolated pressure, Adami et al. 2012, in both choices). Next to a wall a
//               dilated particle then has neighbours rho_0 / rho_i times denser than itself,
//               and the mass form makes it lose density that much faster.
//   neighbours: the Shepard mean of the material particles' densities within the support, as
//               the dummy's stress and velocity are extrapolated.
enum class WallDensity { material, neighbours };

struct SphParameters {
  double spacing = 0.002;       // initial particle spacing dx, m
  double h_over_spacing = 1.3;  // smoothing length h / dx (support 2h)
  double cfl = 0.2;             // dt = cfl * h / max(c + |v|)
  // Monaghan artificial viscosity (Eq. 6): Pi = (-alpha c phi + beta phi^2) / rho_ij,
  // phi = h v.x / (|x|^2 + (epsilon h)^2).
  double viscosity_alpha = 0.1;
  double viscosity_beta = 0.0;
  double viscosity_epsilon = 0.1;  // the paper's 0.1 h singularity guard
  StressRate stress_rate = StressRate::green_naghdi;
  MidStepRotation mid_step_rotation = MidStepRotation::polar_of_mid_f;
  ContinuityForm continuity = ContinuityForm::mass;
  WallDensity wall_density = WallDensity::material;
  // Two material particles closer than this fraction of dx have clumped (the tensile or the
  // pairing instability): checked at every output, reported once, and the run stops there when
  // stop_on_clumping is set. 0 disables the check.
  double clumping_limit = 0.1;
  bool stop_on_clumping = false;
  // A material particle whose density falls below this fraction of the material's reference
  // density has run away, not dilated: the run stops there. With the mass form a dilating
  // particle next to denser ones loses density without bound and the time step with it (a
  // tall column: 1 % of the reference and dt at a tenth within 0.05 s); flowing granular
  // columns keep 17-31 % (263-490 kg/m^3 at 1569). 0 disables the check.
  double density_floor = 0.02;
  // Verlet skin, in units of h: the neighbour candidates of one search hold every pair closer
  // than the support 2h + skin, so they serve the following steps until some particle has
  // moved half the skin since the search (a moving wall within reach has its pairs searched at
  // every step). The pairs each step finds are exactly those within 2h; only the order of
  // their sums depends on when the last search was. 0 searches at every step. Case files: 0.1
  // in 3D, 0 in plane strain.
  double neighbour_skin = 0.0;
  double smoothing_length() const { return h_over_spacing * spacing; }
};

}  // namespace mesosph::sph
