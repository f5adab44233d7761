#pragma once
// Parameters of the 3D-H micromechanical model (Xiong et al. 2021, Table 1) and the documented
// modelling choices where the paper is silent (research/hmodel.md, tagged [I] there).

#include <cstdint>
#include <string>

namespace mesosph::micro {

// Closure of the lateral-grain balance, hmodel.md section 3.
enum class LateralClosure {
  with_g2,     // N2 = N1 cos(alpha) + T1 (1 + sin(alpha)): "new" H-model (2021), Eq. 13 as printed
  without_g2,  // N2 = N1 cos(alpha) + T1 sin(alpha): Nicot et al. 2011
};

// Which terms a hexagon that opened (or failed a guard) removes from Eq. 17, hmodel.md section 6.
enum class FailureLabel {
  per_mesostructure,  // the whole meso-structure gets the "no-contribution" label
  per_hexagon,        // only the failed hexagon's own terms are removed
};

// Meso-structure volume V~ in Eqs. 17-18, hmodel.md section 7.
enum class MesoVolume {
  polyhedron,  // convex hull of the 10 grain centres: l2 l3 (l1 + d2 + d4) / 6 (fits Eq. 21
               // exactly)
  box,         // l1 l2 l3 (does not reproduce Eq. 21; kept for comparison)
};

// How a failed meso-structure (an open hexagon, or one outside the opening-angle guard) comes
// back, hmodel.md section 6 rule 3, and whether new ones are born (docs/critical-state.md).
enum class Reactivation {
  // Default. A failed meso-structure is replaced in the same orientation by one born at the RVE's
  // current void ratio: touching, no force, with the opening angle that Eq. 21 gives for that void
  // ratio. Continued shearing then reaches a critical state, the same void ratio and stress ratio
  // from dense and loose packings. Where the RVE is looser than any meso-structure (e above the
  // maximum of Eq. 21) none is born: failed ones follow the paper's rule until it is compacted.
  // Departs from the paper's "no new local meso-structure can appear during a loading program".
  renew_at_void_ratio,
  // The paper's rule (Sec. 3.4): keep integrating the geometry of the open hexagon with zero
  // forces; it is active again as soon as both its overlaps are non-negative, with T = 0. No
  // meso-structure is ever born: under continued shear the RVE loses its contacts and softens.
  paper,
  // A variant of the paper's rule: while open, follow only the imposed lengths; re-create the
  // hexagon (T1 = 0, N2 = N1 cos(alpha)) as soon as such a configuration with non-negative
  // overlaps fits them.
  recreate_from_lengths,
};

// Beyond V* ~ 1.85 the quartic of Eq. 27 rises again, which no capillary bridge between touching
// spheres does; at w_c = 10 % the vertical bridges reach V* ~ 2.4 (hmodel.md section 12).
enum class CapillaryFit {
  clamp_at_minimum,  // use F*(min(V*, V*_min)), V*_min = where the quartic stops decreasing
  raw_polynomial,    // the quartic as printed, for any V*
};

// Which meso-structures carry capillary bridges in Eq. 34-35.
enum class CapillaryBridges {
  // A bridge holds while its contact gap is below the rupture distance V^(1/3) (Lian et al. 1993,
  // zero contact angle), whatever the meso-structure's label: separated grains stay bridged.
  until_rupture,
  // Only contributing (unlabelled) meso-structures, with the label removing the whole
  // V~ sigma~^cap of Eq. 35.
  contributing_only,
};

struct MicroParameters {
  double kn_over_r = 1.9e9;            // Pa, normal contact stiffness over grain radius (Table 1)
  double kt_over_kn = 0.6;             // tangential over normal stiffness (Table 1)
  double e0 = 0.53;                    // initial void ratio, sets alpha0 by Eq. 21 (Table 1)
  double phi_g_deg = 25.0;             // inter-granular friction angle in degrees (Table 1)
  double grain_radius_m = 0.5e-3;      // physical grain radius; only the capillary forces need it
  double water_content = 0.0;          // gravimetric water content w_c (Table 1 wet case: 0.10)
  double max_strain_increment = 1e-4;  // largest strain component per sub-step (hmodel.md 10)
  LateralClosure closure = LateralClosure::with_g2;
  FailureLabel label = FailureLabel::per_mesostructure;
  MesoVolume volume = MesoVolume::polyhedron;
  Reactivation reactivation = Reactivation::renew_at_void_ratio;
  CapillaryFit capillary_fit = CapillaryFit::clamp_at_minimum;
  CapillaryBridges capillary_bridges = CapillaryBridges::until_rupture;
  // The wait of open blocks (RveState::blocks): a block of meso_block meso-structures with no
  // contact that can close keeps accumulating its strain while the rest of its RVE is updated.
  // Only where the RVE's own wait applies (RveModel::has_free_strain_bound).
  bool lazy_open_blocks = true;
};

// Throws std::invalid_argument naming the key (e.g. "micro.kn_over_r"), the value and the range.
void validate(const MicroParameters& parameters);

// Opening angle alpha0 (radians) of the virgin meso-structure for a void ratio e0, by Eq. 21,
// on its monotonic branch (about 35.6 to 74.7 degrees). Throws std::invalid_argument if e0 is
// outside (0, e_max).
double initial_opening_angle(double e0);

// The same inverse of Eq. 21 for many calls (the birth angle of Reactivation::renew_at_void_ratio,
// once per RVE update): a table in e with one Newton step, within 1e-12 rad of the bisection.
// e must lie in (0, max_void_ratio()).
double opening_angle_of_void_ratio(double e);

// Void ratio of Eq. 21 for an opening angle alpha (radians).
double void_ratio_of_opening_angle(double alpha);

// Largest void ratio the 10-grain meso-structure can reach (about 1.089 at alpha = 74.7 deg).
double max_void_ratio();

const char* to_string(LateralClosure closure);
const char* to_string(FailureLabel label);
const char* to_string(MesoVolume volume);
const char* to_string(Reactivation reactivation);
const char* to_string(CapillaryFit fit);
const char* to_string(CapillaryBridges bridges);

}  // namespace mesosph::micro
