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

// How an open hexagon comes back, hmodel.md section 6 rule 3.
enum class Reactivation {
  // Keep integrating the geometry of the open hexagon with zero forces (2D-code way); it is active
  // again as soon as both its overlaps are non-negative, with T = 0.
  integrate_open_geometry,
  // While open, follow only the imposed lengths; re-create the hexagon (T1 = 0,
  // N2 = N1 cos(alpha)) as soon as such a configuration with non-negative overlaps fits them.
  recreate_from_lengths,
  // Beyond the paper (which lets no new meso-structure appear): a meso-structure that fails (a
  // hexagon opens or leaves the opening-angle range) is replaced in the same orientation by a
  // virgin one, touching with no force. The gap the flow opened is forgotten, so the next
  // compression in that direction is carried at once, as grains that separate find new
  // neighbours; with the paper's rule the same gap has to be closed by as much compression.
  renew_failed,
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
  Reactivation reactivation = Reactivation::integrate_open_geometry;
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
