// The two run-outs of a deposit: the farthest particle's, and the front of the bulk, which
// 99 % of the mass lies behind.
#include "solver/scenario/column_metrics.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace {

using namespace mesosph;
using namespace mesosph::scenario;

CaseConfig plane_strain_a1() {
  return read_case_file(std::string(MESOSPH_CASES_DIR) + "/collapse/a1.0-plane-strain.toml",
                        {"micro.orientations=12"});
}

// A block of columns x layers particles of unit mass from the back wall, and single particles
// of the given masses at lattice columns farther out.
sph::ParticleSet<2> block_and_strays(const CaseConfig& c, int columns, int layers,
                                     const std::vector<std::pair<int, double>>& strays) {
  const double dx = c.sph.spacing;
  sph::ParticleSet<2> p;
  p.resize(static_cast<std::size_t>(columns * layers) + strays.size());
  std::size_t i = 0;
  const auto place = [&](int column, int layer, double mass) {
    p.position[i] = {c.geometry.column_offset + (column + 0.5) * dx, (layer + 0.5) * dx};
    p.initial_position[i] = p.position[i];
    p.mass[i++] = mass;
  };
  for (int column = 0; column < columns; ++column)
    for (int layer = 0; layer < layers; ++layer) place(column, layer, 1.0);
  for (const auto& [column, mass] : strays) place(column, 0, mass);
  return p;
}

TEST(BulkFront, LeavesOutTheLastPerCentOfTheMass) {
  const CaseConfig c = plane_strain_a1();
  const double dx = c.sph.spacing, li = c.geometry.column_length, x0 = c.geometry.column_offset;
  // 100 particles in 20 columns, one more thrown to column 60: 100 / 101 > 99 %.
  const ColumnMetrics m = measure_column<2>(c, block_and_strays(c, 20, 5, {{60, 1.0}}), 0.5);
  EXPECT_NEAR(m.front_x - x0, 61.0 * dx, 1e-12);
  EXPECT_NEAR(m.bulk_front_x - x0, 20.0 * dx, 1e-12);
  EXPECT_NEAR(m.L_bulk_norm, (20.0 * dx - li) / li, 1e-12);  // 20 x 6.25 mm: 0.25
  EXPECT_NEAR(m.L_norm, (61.0 * dx - li) / li, 1e-12);
  // Two thrown particles are 2 / 102 of the mass: the nearer one is in the bulk.
  const ColumnMetrics two =
      measure_column<2>(c, block_and_strays(c, 20, 5, {{60, 1.0}, {40, 1.0}}), 0.5);
  EXPECT_NEAR(two.bulk_front_x - x0, 41.0 * dx, 1e-12);
}

TEST(BulkFront, CountsMassNotParticles) {
  const CaseConfig c = plane_strain_a1();
  const double dx = c.sph.spacing, x0 = c.geometry.column_offset;
  // One particle, but 5 / 105 of the mass.
  const ColumnMetrics m = measure_column<2>(c, block_and_strays(c, 20, 5, {{60, 5.0}}), 0.5);
  EXPECT_NEAR(m.bulk_front_x - x0, 61.0 * dx, 1e-12);
}

}  // namespace
