// Drained plane-strain (biaxial) compression of one RVE: z compressed, the strain along y held at
// zero, the stress along x held at p0. Known answers: the elastic start of an isotropic solid
// (sigma_yy grows by nu times sigma_zz, sigma_zz by E / (1 - nu^2) times the strain), the
// intermediate principal stress along y, and a plane-strain friction angle above the triaxial
// one, as in sands.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "solver/micro/element_test.hpp"
#include "solver/micro/orientations.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

ElementTestOptions biaxial(double p0, int orientations, double final_strain, double step) {
  ElementTestOptions options;
  options.kind = ElementTestKind::biaxial;
  options.p0 = p0;
  options.orientations = orientations;
  options.final_strain = final_strain;
  options.strain_step = step;
  return options;
}

TEST(Biaxial, StartsAsAnIsotropicElasticSolidInPlaneStrain) {
  // At 1e-7 strain per step nothing slides yet (sliding starts near 1e-5 at 100 kPa).
  // The lateral stress is held to 0.1 Pa, so that its misses do not enter sigma_yy.
  ElementTestOptions options = biaxial(1e5, 1000, 5e-7, 1e-7);
  options.stress_tolerance = 1e-6;
  const ElementResult r = run_element_test(options);
  ASSERT_TRUE(r.stopped.empty()) << r.stopped;
  ASSERT_EQ(r.records.size(), 6u);
  const ElementRecord& start = r.records.front();
  const ElementRecord& end = r.records.back();
  EXPECT_NEAR(end.active_fraction, 1.0, 1e-12);  // the weights sum to 1
  const auto orientations =
      std::make_shared<const OrientationSet>(OrientationSet::quadrature(1000, 1));
  const RveModel model(options.micro, orientations);
  const ElasticModuli& moduli = model.elastic_moduli();
  const double k = moduli.bulk, g = moduli.shear;
  const double nu = (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g));
  const double young = 9.0 * k * g / (3.0 * k + g);
  const double d_zz = end.stress(2, 2) - start.stress(2, 2);
  const double d_yy = end.stress(1, 1) - start.stress(1, 1);
  const double ratio = d_yy / d_zz;
  const double modulus = -d_zz / end.axial_strain;
  std::printf(
      "elastic start: d sigma_yy / d sigma_zz %.4f (nu = %.4f), plane-strain modulus %.4g "
      "Pa (E / (1 - nu^2) = %.4g)\n",
      ratio, nu, modulus, young / (1.0 - nu * nu));
  // The orientation average of 1000 meso-structures is isotropic within a few per mille.
  EXPECT_NEAR(ratio, nu, 0.01 * nu);
  EXPECT_NEAR(modulus, young / (1.0 - nu * nu), 0.01 * young);
  EXPECT_NEAR(end.stress(0, 0), -1e5, 0.1);
}

TEST(Biaxial, TheOutOfPlaneStressIsTheIntermediateOne) {
  const ElementResult r = run_element_test(biaxial(1e5, 1000, 0.04, 1e-4));
  ASSERT_TRUE(r.stopped.empty()) << r.stopped;
  for (const ElementRecord& row : r.records) {
    if (row.axial_strain == 0.0) continue;
    // Compression-positive s3 = -sigma_xx (held) <= s2 = -sigma_yy <= s1 = -sigma_zz, within
    // the control's 1 % misses where a group of meso-structures fails in one step.
    EXPECT_LE(-row.stress(0, 0), -row.stress(1, 1) + 0.01e5) << "at " << row.axial_strain;
    EXPECT_LE(-row.stress(1, 1), -row.stress(2, 2)) << "at " << row.axial_strain;
    EXPECT_NEAR(row.stress(0, 0), -1e5, 0.02e5) << "at " << row.axial_strain;
  }
}

TEST(Biaxial, PlaneStrainFrictionAngleExceedsTheTriaxialOne) {
  // Sands show a plane-strain peak angle a few degrees above the triaxial one; so does the RVE.
  const ElementResult plane = run_element_test(biaxial(1e5, 1000, 0.05, 1e-4));
  ElementTestOptions options = biaxial(1e5, 1000, 0.05, 1e-4);
  options.kind = ElementTestKind::triaxial;
  const ElementResult triaxial = run_element_test(options);
  ASSERT_TRUE(plane.stopped.empty()) << plane.stopped;
  ASSERT_TRUE(triaxial.stopped.empty()) << triaxial.stopped;
  std::printf("peak friction angle: plane strain %.2f deg (s1/s3 %.3f), triaxial %.2f deg\n",
              plane.phi_peak_deg, plane.peak_principal_ratio, triaxial.phi_peak_deg);
  const double ratio = plane.peak_principal_ratio;
  EXPECT_NEAR(plane.phi_peak_deg,
              std::asin((ratio - 1.0) / (ratio + 1.0)) * 180.0 / 3.14159265358979323846, 1e-9);
  EXPECT_GT(plane.phi_peak_deg, triaxial.phi_peak_deg + 2.0);
  // Still a frictional peak: above phi_g, below the 60 deg of a near-vertical cut.
  EXPECT_GT(plane.phi_peak_deg, 25.0);
  EXPECT_LT(plane.phi_peak_deg, 60.0);
}

TEST(Biaxial, PerHexagonLabelCarriesTheLoadOutOfPlane) {
  // With the per-hexagon label a meso-structure whose hexagon A opens as x extends keeps its
  // hexagon B in the (n, w) plane, held along y by the plane-strain constraint: at 1 kPa the RVE
  // carries many times the stress ratio of any frictional material while it dilates along x.
  // This is why a plane-strain column stands under that label (docs/results.md, Collapses).
  // Under the paper's rule, where failed meso-structures stay failed.
  ElementTestOptions options = biaxial(1e3, 200, 0.02, 1e-5);
  options.micro.reactivation = Reactivation::paper;
  const ElementResult paper = run_element_test(options);
  options.micro.label = FailureLabel::per_hexagon;
  const ElementResult per_hexagon = run_element_test(options);
  std::printf("s1/s3 at 1 kPa: per meso-structure %.2f (%s), per hexagon %.2f, eps_v %.3f\n",
              paper.peak_principal_ratio, paper.stopped.empty() ? "completed" : "stopped",
              per_hexagon.peak_principal_ratio, per_hexagon.records.back().volumetric_strain);
  EXPECT_LT(paper.peak_principal_ratio, 12.0);  // phi below 58 deg
  EXPECT_GT(per_hexagon.peak_principal_ratio, 3.0 * paper.peak_principal_ratio);
  EXPECT_TRUE(per_hexagon.stopped.empty()) << per_hexagon.stopped;
  EXPECT_LT(per_hexagon.records.back().volumetric_strain, -0.2);  // dilation beyond 20 %
}

}  // namespace
}  // namespace mesosph::micro
