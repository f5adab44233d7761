// RveState::blocks: the wait of open blocks of meso-structures inside an RVE that still carries
// stress (MicroParameters::lazy_open_blocks). Checked against what it promises: a block's bound
// holds for that block alone (no strain of twice its size lets one of its contacts close); a
// waiting block is not touched and holds the strain it was given; the RVE's stress follows the
// update without the wait to within the volume the waiting blocks have not yet taken; the RVE's
// own free strain is what every block can still take; an RVE with nothing open is updated exactly
// as without the wait.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "solver/micro/mesostructure.hpp"
#include "solver/micro/parameters.hpp"
#include "solver/micro/rve.hpp"
#include "tests/support/random_strain.hpp"

namespace mesosph::micro {
namespace {

std::shared_ptr<const OrientationSet> grid(int count) {
  return std::make_shared<const OrientationSet>(OrientationSet::quadrature(count, 3));
}

// The free strain and the blocks' waits apply under the paper's rule only: renewed
// meso-structures are born in contact.
MicroParameters papers_rule() {
  MicroParameters p;
  p.reactivation = Reactivation::paper;
  return p;
}

MicroParameters without_block_wait() {
  MicroParameters p = papers_rule();
  p.lazy_open_blocks = false;
  return p;
}

using testing::random_direction;

// Extension along x under lateral compression, from 1 kPa, in steps of 1e-6: the meso-structures
// along x open, those across it stay loaded.
Eigen::Matrix3d stretch() {
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
  d.diagonal() << 1.0, -0.5, -0.5;
  return d / d.norm();
}

// Opened by `every` (no block waits on the way), then given the blocks of `waiting`, with nothing
// pending.
RveState partly_open(const RveModel& waiting, const RveModel& every, double strain) {
  RveState state = every.isotropic_state(1e3);
  const int steps = static_cast<int>(std::ceil(strain / 1e-6));
  for (int k = 0; k < steps; ++k) every.update(state, stretch() * (strain / steps));
  state.blocks.assign(static_cast<std::size_t>(state.stride / meso_block), {});
  waiting.refresh(state);
  return state;
}

int waiting_candidates(const RveState& state) {
  return static_cast<int>(std::count_if(state.blocks.begin(), state.blocks.end(),
                                        [](const BlockWait& b) { return b.free_strain > 0.0; }));
}

bool block_contributes(const RveModel& model, const RveState& state, int b) {
  const std::vector<MesoProbe> probes = model.probe(state);
  for (int m = b * meso_block; m < std::min(state.count, (b + 1) * meso_block); ++m)
    if (probes[static_cast<std::size_t>(m)].contributing) return true;
  return false;
}

constexpr double opening_strain = 3e-4;

TEST(BlockWait, APartlyOpenRveHasOpenBlocksAndStillCarriesStress) {
  const RveModel model(papers_rule(), grid(60));
  const RveModel every(without_block_wait(), grid(60));
  ASSERT_TRUE(model.blocks_wait());
  const RveState state = partly_open(model, every, opening_strain);
  ASSERT_EQ(state.blocks.size(), static_cast<std::size_t>(state.stride / meso_block));
  EXPECT_GT(state.active_fraction, 0.0);
  EXPECT_GT(model.stress(state).norm(), 0.0);
  EXPECT_EQ(state.free_strain, 0.0);  // the RVE itself cannot wait
  const int open = waiting_candidates(state);
  EXPECT_GE(open, 1);
  EXPECT_LT(open, static_cast<int>(state.blocks.size()));
  for (int b = 0; b < static_cast<int>(state.blocks.size()); ++b) {
    if (state.blocks[static_cast<std::size_t>(b)].free_strain > 0.0) {
      EXPECT_FALSE(block_contributes(model, state, b)) << b;
    }
  }
}

TEST(BlockWait, NoStrainOfTwiceItsBoundClosesAContactOfTheBlock) {
  // Each open block's bound, checked on the update without the wait (every meso-structure
  // advanced): 100 random directions of twice the bound leave the block without contribution.
  const RveModel waiting(papers_rule(), grid(60));
  const RveModel every(without_block_wait(), grid(60));
  std::mt19937 random(11);
  for (const double strain : {2e-4, 3e-4, 1e-3}) {
    const RveState start = partly_open(waiting, every, strain);
    for (int b = 0; b < static_cast<int>(start.blocks.size()); ++b) {
      const double bound = start.blocks[static_cast<std::size_t>(b)].free_strain;
      if (!(bound > 0.0)) continue;
      for (int trial = 0; trial < 100; ++trial) {
        RveState state = start;
        state.blocks.clear();  // the model without the wait advances every block
        every.update(state, 2.0 * bound * random_direction(random));
        EXPECT_FALSE(block_contributes(every, state, b))
            << "opened by " << strain << ", block " << b << ", trial " << trial;
      }
    }
  }
}

TEST(BlockWait, AWaitingBlockIsNotTouchedAndHoldsItsStrain) {
  const RveModel model(papers_rule(), grid(60));
  const RveModel every(without_block_wait(), grid(60));
  RveState state = partly_open(model, every, opening_strain);
  const RveState before = state;
  double least = std::numeric_limits<double>::infinity();
  for (const BlockWait& b : state.blocks)
    if (b.free_strain > 0.0) least = std::min(least, b.free_strain);
  ASSERT_TRUE(std::isfinite(least));
  // Three increments whose sum stays below the least bound: every open block waits through them.
  const Eigen::Matrix3d increment = 0.3 * least * stretch();
  int waited = 0;
  for (int k = 0; k < 3; ++k) {
    RveModel::BlockCounts counts;
    model.update(state, increment, &counts);
    EXPECT_EQ(counts.advanced + counts.waited, static_cast<int>(state.blocks.size()));
    waited += counts.waited;
  }
  EXPECT_EQ(waited, 3 * waiting_candidates(before));
  const Eigen::Matrix3d held = 3.0 * increment;
  for (int b = 0; b < static_cast<int>(state.blocks.size()); ++b) {
    const BlockWait& w = state.blocks[static_cast<std::size_t>(b)];
    if (before.blocks[static_cast<std::size_t>(b)].free_strain > 0.0) {
      for (int i = b * meso_block_doubles; i < (b + 1) * meso_block_doubles; ++i)
        EXPECT_EQ(state.fields[static_cast<std::size_t>(i)],
                  before.fields[static_cast<std::size_t>(i)]);
      // Compression-positive, as the kernel takes it.
      EXPECT_NEAR(w.pending[0], -held(0, 0), 1e-18);
      EXPECT_NEAR(w.pending[1], -held(1, 1), 1e-18);
      EXPECT_NEAR(w.pending[2], -held(2, 2), 1e-18);
      EXPECT_EQ(w.volume, before.blocks[static_cast<std::size_t>(b)].volume);
    } else {
      for (double x : w.pending) EXPECT_EQ(x, 0.0);
    }
  }
}

TEST(BlockWait, TheStressFollowsTheUpdateWithoutTheWait) {
  // The same path with and without the wait: on from the partly open state in small random
  // increments, then back along the opening path until the open blocks load again. The blocks
  // that do not wait see the same strains in the same sub-steps; the waiting ones add no stress,
  // only a volume that lags by their pending strain, and take their strain later in coarser
  // sub-steps.
  const RveModel waiting(papers_rule(), grid(60));
  const RveModel every(without_block_wait(), grid(60));
  RveState a = partly_open(waiting, every, opening_strain);
  RveState b = a;
  b.blocks.clear();
  std::mt19937 random(5);
  std::uint64_t advanced = 0, waited = 0;
  double worst = 0.0;
  const double active_before = a.active_fraction;
  for (int k = 0; k < 600; ++k) {
    const Eigen::Matrix3d increment = k < 200
                                          ? Eigen::Matrix3d(2e-7 * random_direction(random))
                                          : Eigen::Matrix3d(-1e-6 * Eigen::Matrix3d::Identity());
    RveModel::BlockCounts counts;
    const Eigen::Matrix3d sa = waiting.update(a, increment, &counts);
    const Eigen::Matrix3d sb = every.update(b, increment);
    advanced += static_cast<std::uint64_t>(counts.advanced);
    waited += static_cast<std::uint64_t>(counts.waited);
    worst = std::max(worst, (sa - sb).norm() / sb.norm());
  }
  std::printf("blocks advanced %llu, waited %llu; largest stress difference %.3g of the stress\n",
              static_cast<unsigned long long>(advanced), static_cast<unsigned long long>(waited),
              worst);
  std::printf("active fraction %.3f at the start, %.3f and %.3f at the end\n", active_before,
              a.active_fraction, b.active_fraction);
  EXPECT_GT(waited, advanced / 10);                   // the wait is at work
  EXPECT_GT(b.active_fraction, active_before + 0.1);  // and the path did load open blocks again
  EXPECT_LT(worst, 1e-4);
}

TEST(BlockWait, CompressionLoadsTheOpenedRveAtTheSameStep) {
  // A block's bound shrinks with its gap, so a block nearing contact is advanced at every step:
  // the RVE opened along three paths, compressed back along each, carries stress again at the
  // same step as without the wait.
  const RveModel waiting(papers_rule(), grid(60));
  const RveModel every(without_block_wait(), grid(60));
  Eigen::Matrix3d uneven = Eigen::Matrix3d::Zero();
  uneven.diagonal() << 1.0, 0.4, 0.2;
  Eigen::Matrix3d sheared = 0.3 * Eigen::Matrix3d::Identity();
  sheared(0, 1) = sheared(1, 0) = 0.25;
  for (const Eigen::Matrix3d& path :
       {Eigen::Matrix3d(Eigen::Matrix3d::Identity() / std::sqrt(3.0)),
        Eigen::Matrix3d(uneven / uneven.norm()), Eigen::Matrix3d(sheared / sheared.norm())}) {
    RveState b = every.isotropic_state(1e3);
    for (int k = 0; k < 100; ++k) every.update(b, 1e-5 * path);
    ASSERT_EQ(b.active_fraction, 0.0);
    RveState a = b;
    a.blocks.assign(static_cast<std::size_t>(a.stride / meso_block), {});
    waiting.refresh(a);
    const auto loaded_at = [&](const RveModel& model, RveState state) {
      for (int k = 1; k <= 20000; ++k) {
        if (model.update(state, -1e-7 * path).norm() > 0.0) return k;
      }
      return -1;
    };
    const int with_wait = loaded_at(waiting, a), without = loaded_at(every, b);
    ASSERT_GT(without, 100);
    EXPECT_EQ(with_wait, without) << path;
  }
}

TEST(BlockWait, TheRvesFreeStrainIsWhatEveryBlockCanStillTake) {
  const RveModel model(papers_rule(), grid(60));
  // Fully open: every block has a bound, and the RVE waits while none is exceeded.
  RveState state = model.isotropic_state(1e3);
  for (int k = 0; k < 100; ++k) model.update(state, 1e-5 * Eigen::Matrix3d::Identity());
  ASSERT_EQ(state.active_fraction, 0.0);
  double least = std::numeric_limits<double>::infinity();
  for (const BlockWait& b : state.blocks) {
    ASSERT_GT(b.free_strain, 0.0);
    least = std::min(
        least,
        b.free_strain - std::sqrt(b.pending[0] * b.pending[0] + b.pending[1] * b.pending[1] +
                                  b.pending[2] * b.pending[2] +
                                  2.0 * (b.pending[3] * b.pending[3] + b.pending[4] * b.pending[4] +
                                         b.pending[5] * b.pending[5])));
  }
  EXPECT_EQ(state.free_strain, least);
  // Never below the bound over the whole RVE at once (the least gap over the longest length).
  const ClosureReach reach =
      closure_reach(model.orientations(), state.fields.data(), state.stride, true);
  EXPECT_GE(state.free_strain, model.free_strain(reach.gap, reach.longest_length) * (1.0 - 1e-12) -
                                   1e-3 * 1e-5 * std::sqrt(3.0));
  // And it is recomputed to the bit from the blocks (a checkpoint keeps them).
  RveState copy = state;
  copy.free_strain = -1.0;
  model.refresh_free_strain(copy);
  EXPECT_EQ(copy.free_strain, state.free_strain);
}

TEST(BlockWait, AnRveWithNothingOpenIsUpdatedExactlyAsWithoutTheWait) {
  // Before anything opens the blocks run as one, the same call as without the wait.
  const RveModel waiting(papers_rule(), grid(60));
  const RveModel every(without_block_wait(), grid(60));
  RveState a = waiting.isotropic_state(1e4), b = every.isotropic_state(1e4);
  std::mt19937 random(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix3d increment =
        3e-6 * random_direction(random) - 1e-6 * Eigen::Matrix3d::Identity();
    RveModel::BlockCounts counts;
    const Eigen::Matrix3d sa = waiting.update(a, increment, &counts);
    const Eigen::Matrix3d sb = every.update(b, increment);
    ASSERT_EQ(counts.waited, 0);
    ASSERT_EQ(sa, sb) << "increment " << k;
  }
  EXPECT_EQ(a.fields, b.fields);
}

TEST(BlockWait, OnlyWhereTheRvesOwnWaitApplies) {
  MicroParameters wet;
  wet.water_content = 0.1;
  MicroParameters renew;
  renew.reactivation = Reactivation::renew_at_void_ratio;
  for (const MicroParameters& p : {wet, renew, without_block_wait()}) {
    const RveModel model(p, grid(60));
    EXPECT_FALSE(model.blocks_wait());
    EXPECT_TRUE(model.isotropic_state(1e3).blocks.empty());
  }
}

}  // namespace
}  // namespace mesosph::micro
