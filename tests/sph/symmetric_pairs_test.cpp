// Each pair of a search once, and its transpose complete and in one order for any thread count.
#include "solver/sph/symmetric_pairs.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "solver/sph/vector_types.hpp"

namespace mesosph::sph {
namespace {

std::vector<Vec<3>> random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<3>> x(n);
  for (auto& p : x) p = Vec<3>(u(rng), u(rng), u(rng));
  return x;
}

// Candidates j > k within `radius`, filled by particle in a shuffled order (a search gives them
// in the order of a cell scan, not ascending).
PairList forward_candidates(const std::vector<Vec<3>>& x, double radius, unsigned seed) {
  PairList list;
  list.resize(x.size());
  std::mt19937 rng(seed);
  for (std::size_t b = 0; b < list.block_count(); ++b) {
    PairList::Block& block = list.block(b);
    block.clear();
    const std::size_t end = std::min(x.size(), (b + 1) * PairList::kBlockSize);
    for (std::size_t k = b * PairList::kBlockSize; k < end; ++k) {
      std::vector<std::uint32_t> js;
      for (std::size_t j = k + 1; j < x.size(); ++j)
        if ((x[k] - x[j]).norm() < radius) js.push_back(static_cast<std::uint32_t>(j));
      std::shuffle(js.begin(), js.end(), rng);
      for (const std::uint32_t j : js) block.add(j, 0.0);
      block.close_particle();
    }
  }
  return list;
}

TEST(SymmetricPairs, HoldsEachPairOnceAndItsTransposeByAscendingFirst) {
  const std::vector<Vec<3>> x = random_points(700, 3);  // three blocks of PairList
  const double radius = 0.15;
  SymmetricPairs pairs;
  pairs.assign(forward_candidates(x, radius, 5), x.size());

  std::set<std::pair<std::uint32_t, std::uint32_t>> expected, slots;
  for (std::uint32_t k = 0; k < x.size(); ++k)
    for (std::uint32_t j = k + 1; j < x.size(); ++j)
      if ((x[k] - x[j]).norm() < radius) expected.emplace(k, j);
  ASSERT_GT(expected.size(), 2000u);
  for (std::uint32_t k = 0; k < x.size(); ++k)
    for (std::uint32_t s = pairs.first_begin(k); s < pairs.first_begin(k + 1); ++s)
      EXPECT_TRUE(slots.emplace(k, pairs.second(s)).second) << "a pair twice";
  EXPECT_EQ(slots, expected);

  std::size_t entries = 0;
  for (std::uint32_t k = 0; k < x.size(); ++k) {
    for (std::uint32_t e = pairs.second_begin(k); e < pairs.second_begin(k + 1); ++e, ++entries) {
      const std::uint32_t l = pairs.first(e), s = pairs.slot(e);
      EXPECT_LT(l, k);
      if (e > pairs.second_begin(k)) {
        EXPECT_GT(l, pairs.first(e - 1));
      }
      EXPECT_GE(s, pairs.first_begin(l));
      EXPECT_LT(s, pairs.first_begin(l + 1));
      EXPECT_EQ(pairs.second(s), k);
    }
  }
  EXPECT_EQ(entries, expected.size());
}

TEST(SymmetricPairs, TransposeDoesNotDependOnTheThreadCount) {
  const std::vector<Vec<3>> x = random_points(900, 11);
  const PairList candidates = forward_candidates(x, 0.12, 2);
  const int max_threads = omp_get_max_threads();
  auto transpose = [&](int threads) {
    omp_set_num_threads(threads);
    SymmetricPairs pairs;
    pairs.assign(candidates, x.size());
    std::vector<std::uint32_t> flat;
    for (std::uint32_t k = 0; k < x.size(); ++k)
      for (std::uint32_t e = pairs.second_begin(k); e < pairs.second_begin(k + 1); ++e) {
        flat.push_back(k);
        flat.push_back(pairs.first(e));
        flat.push_back(pairs.slot(e));
      }
    return flat;
  };
  const auto one = transpose(1);
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(transpose(2), one);
  EXPECT_EQ(transpose(3), one);
  omp_set_num_threads(max_threads);
}

}  // namespace
}  // namespace mesosph::sph
