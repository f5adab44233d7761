// Neighbour search against brute force on random point sets, 2D and 3D.
#include "solver/sph/cell_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace mesosph::sph {
namespace {

template <int Dim>
void check_against_brute_force(std::size_t n, double box, double radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-box, box);
  std::vector<Vec<Dim>> points(n);
  for (auto& p : points)
    for (int d = 0; d < Dim; ++d) p[d] = u(rng);
  CellList<Dim> cells;
  cells.build(points, radius);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> found;
    cells.for_each_within(points[i], radius, [&](std::uint32_t j, const Vec<Dim>& xj) {
      EXPECT_EQ(xj, points[j]);
      found.push_back(j);
    });
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < n; ++j)
      if ((points[i] - points[j]).squaredNorm() < radius * radius)
        expected.push_back(static_cast<std::uint32_t>(j));
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "point " << i;
    pairs += found.size();
  }
  EXPECT_GT(pairs, n);  // the test exercised real neighbourhoods, not only self-pairs
  // Queries from outside the binned box still find the points near them.
  Vec<Dim> outside = Vec<Dim>::Constant(box + 0.5 * radius);
  std::size_t near = 0, brute = 0;
  cells.for_each_within(outside, radius, [&](std::uint32_t, const Vec<Dim>&) { ++near; });
  for (const auto& p : points) brute += (p - outside).squaredNorm() < radius * radius;
  EXPECT_EQ(near, brute);
}

TEST(CellList, EqualsBruteForce2D) {
  check_against_brute_force<2>(2000, 1.0, 0.07, 1);
}
TEST(CellList, EqualsBruteForce3D) {
  check_against_brute_force<3>(3000, 1.0, 0.15, 2);
}
TEST(CellList, EqualsBruteForceClustered) {
  check_against_brute_force<2>(500, 0.01, 0.004, 3);
}

// A cell list built on `points`, with `movable` named, must have the cells and order of a new
// build whenever move() takes new positions.
template <int Dim>
void expect_same_as_new_build(const CellList<Dim>& moved, const std::vector<Vec<Dim>>& points,
                              double cell_size, const std::vector<std::uint32_t>& movable) {
  CellList<Dim> fresh;
  fresh.build(points, cell_size, 1, movable);
  ASSERT_EQ(moved.cell_count(), fresh.cell_count());
  const auto a = moved.order(), b = fresh.order();
  ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
  const auto pa = moved.sorted_positions(), pb = fresh.sorted_positions();
  ASSERT_TRUE(std::equal(pa.begin(), pa.end(), pb.begin(), pb.end()));
}

TEST(CellList, MovedPointsKeepTheOrderOfANewBuildOrAskForOne) {
  // A wall of points rising past fixed ones, as the gate's dummies do beside the floor's: small
  // steps within the cells are taken as they are, and the order is a new build's; a step that
  // takes a point into another cell, or moves the box's lowest corner, or adds a row of cells,
  // is refused and leaves the cells as they were.
  const double cell = 0.1;
  std::vector<Vec<2>> points;
  std::vector<std::uint32_t> movable;
  for (int a = 0; a < 20; ++a) points.push_back(Vec<2>(0.013 + 0.05 * a, -0.02));  // floor
  for (int a = 0; a < 6; ++a) {
    movable.push_back(static_cast<std::uint32_t>(points.size()));
    points.push_back(Vec<2>(0.61, 0.011 + 0.0437 * a));  // the gate, below the top of the box
  }
  points.push_back(Vec<2>(0.2, 0.5));  // fixed, above the gate: the box's top
  CellList<2> cells;
  cells.build(points, cell, 1, movable);
  int taken = 0, refused = 0, rows_added = 0;
  for (int step = 0; step < 400; ++step) {
    std::vector<Vec<2>> next = points;
    for (const std::uint32_t i : movable) next[i].y() += 0.001;
    // Refused exactly when a point changes cell rows (counted from the floor, the box's lowest
    // y) or the grid grows a row.
    int crossed = 0;
    for (const std::uint32_t i : movable)
      crossed +=
          std::floor((next[i].y() + 0.02) / cell) != std::floor((points[i].y() + 0.02) / cell);
    CellList<2> fresh;
    fresh.build(next, cell, 1, movable);
    const bool grows = fresh.cell_count() != cells.cell_count();
    rows_added += grows;
    const std::vector<Vec<2>> before(cells.sorted_positions().begin(),
                                     cells.sorted_positions().end());
    const bool took = cells.move(next);
    ASSERT_EQ(took, crossed == 0 && !grows) << "step " << step;
    if (took) {
      ++taken;
      expect_same_as_new_build(cells, next, cell, movable);
    } else {
      ++refused;
      const auto now = cells.sorted_positions();  // nothing changed
      ASSERT_TRUE(std::equal(now.begin(), now.end(), before.begin(), before.end()));
      cells.build(next, cell, 1, movable);
    }
    points = next;
  }
  // 0.4 of rise: the six points cross four cell rows each, and the top one passes the fixed
  // point at 0.5 and adds a row to the grid once above 0.58; all else is taken.
  std::printf("%d moves taken, %d refused\n", taken, refused);
  EXPECT_EQ(rows_added, 1);
  EXPECT_GE(refused, 24);
  EXPECT_GT(taken, 350);
  // The lowest corner of the box is a fixed point's: moving a point below it is refused.
  std::vector<Vec<2>> below = points;
  below[movable[0]].y() = -0.05;
  EXPECT_FALSE(cells.move(below));
}

}  // namespace
}  // namespace mesosph::sph
