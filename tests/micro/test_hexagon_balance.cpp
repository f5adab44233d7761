// hmodel.md section 11, self-check 4: after every increment of every active hexagon, the
// lateral-grain balance holds, the inclined contact stays inside the Coulomb cone, and the
// geometric lengths equal their targets (drift correction).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

constexpr double p0 = 1e5;

struct Residuals {
  double closure = 0.0;  // |N2 - N1 cos - T1 (1 + sin)| / N1, hexagons with N1 >= 0.1 p0 r^2
  double closure_absolute = 0.0;  // the same over p0 r^2, all never-opened hexagons
  double coulomb = 0.0;           // max(|T1| / (tan(phi_g) N1)) - 1
  double length = 0.0;            // |geometric - target| (r)
  int active = 0, sliding = 0, open = 0;
};

// A hexagon that re-closes starts again with T = 0 (hmodel.md section 6, rule 3), so its closure
// is not restored: the balance is checked on hexagons that have never opened.
void check_hexagon(const RveModel& model, const RveState& s, int m, bool hexagon_b, Residuals& r,
                   std::vector<char>& ever_open) {
  const auto v = [&](MesoField a, MesoField b) { return s.value(hexagon_b ? b : a, m); };
  const double ov1 = v(MesoField::a_overlap_inclined, MesoField::b_overlap_inclined);
  const double ov2 = v(MesoField::a_overlap_vertical, MesoField::b_overlap_vertical);
  const double sn = v(MesoField::a_sin_alpha, MesoField::b_sin_alpha);
  const double cs = v(MesoField::a_cos_alpha, MesoField::b_cos_alpha);
  const double t1 = v(MesoField::a_tangential, MesoField::b_tangential);
  const double d1 = 2.0 - ov1, d2 = 2.0 - ov2;
  const double l_lateral = s.value(hexagon_b ? MesoField::l_w : MesoField::l_t, m);
  r.length = std::max({r.length, std::abs(d2 + 2.0 * d1 * cs - s.value(MesoField::l_n, m)),
                       std::abs(2.0 * d1 * sn - l_lateral)});
  EXPECT_NEAR(sn * sn + cs * cs, 1.0, 1e-13);
  char& opened = ever_open[static_cast<std::size_t>(2 * m + (hexagon_b ? 1 : 0))];
  if (ov1 < 0.0 || ov2 < 0.0) {
    ++r.open;
    opened = 1;
    EXPECT_EQ(t1, 0.0);
    return;
  }
  ++r.active;
  if (opened) return;
  const double kn = model.parameters().kn_over_r;
  const double tan_phi = model.constants().hexagon.tan_phi_g;
  const double n1 = kn * ov1, n2 = kn * ov2;
  // Near opening N1 -> 0 while the (second-order) residual does not: hence two measures.
  const double residual = std::abs(n2 - n1 * cs - t1 * (1.0 + sn));
  if (n1 >= 0.1 * p0) r.closure = std::max(r.closure, residual / n1);
  r.closure_absolute = std::max(r.closure_absolute, residual / p0);
  r.coulomb = std::max(r.coulomb, std::abs(t1) / (tan_phi * n1) - 1.0);
  if (std::abs(t1) >= tan_phi * n1 * (1.0 - 1e-12)) ++r.sliding;
}

TEST(HexagonBalance, HoldsAfterEveryIncrementOfADeviatoricPath) {
  // With the blocks' wait and without: a waiting block takes its strain later, in sub-steps of up
  // to max_strain_increment (1e-4) instead of the path's 2e-5.
  // Under the paper's rule, whose hexagons open and stay open (the blocks' wait needs it).
  MicroParameters waiting;
  waiting.reactivation = Reactivation::paper;
  MicroParameters every_block = waiting;
  every_block.lazy_open_blocks = false;
  for (const MicroParameters& parameters : {every_block, waiting}) {
    SCOPED_TRACE(parameters.lazy_open_blocks ? "blocks wait" : "every block at every step");
    const RveModel model(
        parameters, std::make_shared<const OrientationSet>(OrientationSet::quadrature(400, 4)));
    RveState state = model.isotropic_state(p0);
    // Strain-driven axial compression with lateral extension (dilatant-like), 1 % in 2e-5 steps.
    Eigen::Matrix3d step = Eigen::Matrix3d::Zero();
    step(0, 0) = 0.7e-5;
    step(1, 1) = 0.6e-5;
    step(2, 2) = -2e-5;
    step(0, 1) = step(1, 0) = 0.3e-5;
    Residuals worst;
    std::vector<char> ever_open(static_cast<std::size_t>(2 * state.count), 0);
    int sliding_steps = 0;
    for (int i = 0; i < 500; ++i) {
      model.update(state, step);
      Residuals r;
      for (int m = 0; m < state.count; ++m) {
        check_hexagon(model, state, m, false, r, ever_open);
        check_hexagon(model, state, m, true, r, ever_open);
      }
      worst.closure = std::max(worst.closure, r.closure);
      worst.closure_absolute = std::max(worst.closure_absolute, r.closure_absolute);
      worst.coulomb = std::max(worst.coulomb, r.coulomb);
      worst.length = std::max(worst.length, r.length);
      if (r.sliding > 0) ++sliding_steps;
      worst.open = r.open;
      worst.active = r.active;
    }
    std::printf(
        "closure residual %.2e N1 (%.2e p0 r^2), Coulomb excess %.2e, length error %.2e r, "
        "final: %d active, %d open hexagons, %d steps with sliding\n",
        worst.closure, worst.closure_absolute, worst.coulomb, worst.length, worst.active,
        worst.open, sliding_steps);
    EXPECT_GT(sliding_steps, 100);  // the path exercises the plastic corrector
    EXPECT_GT(worst.open, 0);       // and opening
    EXPECT_GT(worst.active, 0);
    EXPECT_LT(worst.closure, 1e-4);   // hmodel.md: 7e-5 with the C term kept
    EXPECT_LT(worst.coulomb, 1e-12);  // T never leaves the cone beyond round-off
    // Second-order error of one linearised step, not accumulated: (delta l)^2 / l ~ 1e-9 r for the
    // path's 2e-5; for a waiting block's sub-steps of up to 1e-4, 25 times that.
    EXPECT_LT(worst.length, parameters.lazy_open_blocks ? 25e-8 : 1e-8);
  }
}

}  // namespace
}  // namespace mesosph::micro
