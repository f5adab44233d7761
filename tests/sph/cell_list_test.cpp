// Neighbour search against brute force on random point sets, 2D and 3D.
#include "solver/sph/cell_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace mesosph::sph
