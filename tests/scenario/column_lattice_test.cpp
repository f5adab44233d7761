// Table 2's cell1183 has 13 particles of 7.5 mm along a 100 mm column: the column as built is
// 97.5 mm, its gate stands at its face, and a column at its start measures [L] = 0 and [H] = 1.
#include "solver/scenario/column_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/scenario/column_metrics.hpp"
#include "solver/scenario/scene_builder.hpp"

namespace {

using namespace mesosph::scenario;

CaseConfig shipped(const std::string& name) {
  return read_case_file(std::string(MESOSPH_CASES_DIR) + "/collapse/" + name + ".toml",
                        {"micro.orientations=12"});
}

TEST(ColumnLattice, AWholeNumberOfParticlesAlongEachSide) {
  const ColumnLattice cell1183 = column_lattice(shipped("cell1183"), 3);
  EXPECT_EQ(cell1183.nx, 13);
  EXPECT_EQ(cell1183.ny, 13);
  EXPECT_EQ(cell1183.nz, 7);  // 50 mm / 7.5 mm = 6.67: Table 2's 13 x 13 x 7 = 1183
  EXPECT_NEAR(cell1183.length, 0.0975, 1e-15);
  EXPECT_NEAR(cell1183.height, 0.0975, 1e-15);
  EXPECT_NEAR(cell1183.width, 0.0525, 1e-15);
  EXPECT_FALSE(cell1183.fills(shipped("cell1183").geometry, 0.0075));

  const CaseConfig a10 = shipped("a1.0-plane-strain");
  const ColumnLattice a1 = column_lattice(a10, 2);
  EXPECT_EQ(a1.nx, 16);
  EXPECT_EQ(a1.nz, 1);
  EXPECT_EQ(a1.width, 0.0);
  EXPECT_TRUE(a1.fills(a10.geometry, a10.sph.spacing));
}

TEST(ColumnLattice, TheBuiltColumnMeasuresZeroRunOutAtItsStart) {
  const CaseConfig config = shipped("cell1183-plane-strain");
  const auto built = build_scene<2>(config);
  ASSERT_EQ(built.scene.particles.size(), 169u);
  ASSERT_GE(built.gate_wall, 0);
  EXPECT_NEAR(built.scene.walls[static_cast<std::size_t>(built.gate_wall)].origin[0], 0.0975,
              1e-15);
  const double t = std::sqrt(0.0975 / config.gravity);  // [t] = 1 on the built height
  const ColumnMetrics m = measure_column<2>(config, built.scene.particles, t);
  EXPECT_NEAR(m.front_x, 0.0975, 1e-15);
  EXPECT_NEAR(m.L_norm, 0.0, 1e-14);
  EXPECT_NEAR(m.bulk_front_x, 0.0975, 1e-15);  // the last column holds 13 of 169
  EXPECT_NEAR(m.L_bulk_norm, 0.0, 1e-14);
  EXPECT_NEAR(m.H_norm, 1.0, 1e-14);
  EXPECT_NEAR(m.t_norm, 1.0, 1e-14);
}

}  // namespace
