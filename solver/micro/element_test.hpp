#pragma once
// Element tests of one RVE: isotropic compression (with extension and recompression), drained
// triaxial compression (lateral stress held by mixed control), drained plane-strain (biaxial)
// compression, oedometric compression and simple shear under constant normal stress. Axis z is
// the axial / normal direction; the biaxial test holds the strain along y at zero, as a
// plane-strain column holds its out-of-plane strain, and the stress along x at p0.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/micro/parameters.hpp"

namespace mesosph::micro {

enum class ElementTestKind { isotropic, triaxial, biaxial, oedometer, shear };
ElementTestKind parse_element_test(const std::string& name);  // throws std::invalid_argument
const char* to_string(ElementTestKind kind);

struct ElementTestOptions {
  ElementTestKind kind = ElementTestKind::triaxial;
  MicroParameters micro;
  double p0 = 1e5;             // Pa, confining pressure (isotropic: target of the compression)
  double final_strain = 0.10;  // axial strain (triaxial, oedometer) or shear strain gamma (shear)
  // Strain per recorded step; 0: 1e-4 p0 / 100 kPa, at most 1e-4 (default_strain_step). Linear
  // contacts store an elastic strain p0 / K, so a step scaled with p0 changes the stress by the
  // same share of p0 at every confinement: 1 kPa then repeats 100 kPa with strains divided by 100.
  double strain_step = 0.0;
  int orientations = 1000;         // approximate count of the orientation quadrature
  std::uint64_t seed = 1;          // psi jitter
  double stress_tolerance = 1e-3;  // mixed control: allowed |sigma - target| / p0
};

double default_strain_step(double p0);

// Throws std::invalid_argument naming the option (element.p0, element.strain, ...).
void validate(const ElementTestOptions& options);

// One row of element.csv. Scalars follow the soil-mechanics convention (compression-positive):
// axial_strain, volumetric_strain (contraction > 0), p, q. `stress` is the tension-positive
// continuum stress.
struct ElementRecord {
  double axial_strain = 0.0;
  double volumetric_strain = 0.0;
  double p = 0.0, q = 0.0, q_over_p = 0.0;
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
  double active_fraction = 0.0;
  double control_residual = 0.0;  // Pa, mixed-control error of that step
};

struct ElementResult {
  std::vector<ElementRecord> records;
  int orientations = 0;
  double strain_step = 0.0;  // the step taken (ElementTestOptions::strain_step resolved)
  double peak_q_over_p = 0.0;
  double axial_strain_at_peak = 0.0;
  // Peak mobilised friction angle. Triaxial (and the kinds without a Mohr-Coulomb reading):
  // sin(phi) = 3 M / (6 + M) at the peak q/p = M. Biaxial: sin(phi) = (s1 - s3) / (s1 + s3) at
  // the peak of s1 / s3, with s1 = -sigma_zz, s3 = -sigma_xx; the intermediate -sigma_yy does
  // not enter, as in Mohr-Coulomb.
  double phi_peak_deg = 0.0;
  double peak_principal_ratio = 0.0;  // biaxial: the peak of sigma_zz / sigma_xx
  double bulk_modulus = 0.0;          // Pa, secant p0 / eps_v of the isotropic confinement
  double max_control_residual = 0.0;  // Pa
  long rve_updates = 0;               // RVE updates spent, mixed-control trials included
  double wall_time_s = 0.0;
  // Empty when the test reached its final strain. Otherwise why and at which strain it stopped:
  // a stress-controlled test stops once its RVE can no longer carry the held stress (every
  // meso-structure open, or the control off by more than p0); `records` end at the last step
  // that still held it.
  std::string stopped;
};

ElementResult run_element_test(const ElementTestOptions& options);

}  // namespace mesosph::micro
