// The blocked (array of structures of arrays) layout of RveState: every field of every
// orientation has its own slot, and the kernel, the scalar read-out and the accessors agree on it.

#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

TEST(StateLayout, EveryFieldOfEveryOrientationHasItsOwnSlot) {
  const RveModel model(MicroParameters{},
                       std::make_shared<const OrientationSet>(OrientationSet::quadrature(100, 1)));
  RveState state = model.virgin_state();
  ASSERT_EQ(state.stride % meso_block, 0);
  ASSERT_EQ(state.fields.size(), static_cast<std::size_t>(meso_field_count * state.stride));
  std::set<std::size_t> slots;
  for (int f = 0; f < meso_field_count; ++f) {
    for (int m = 0; m < state.stride; ++m) {
      const std::size_t i = meso_index(static_cast<MesoField>(f), m);
      EXPECT_LT(i, state.fields.size());
      slots.insert(i);
      state.at(static_cast<MesoField>(f), m) = 1000.0 * f + m;
    }
  }
  EXPECT_EQ(slots.size(), state.fields.size());
  for (int f = 0; f < meso_field_count; ++f) {
    for (int m = 0; m < state.stride; ++m) {
      EXPECT_EQ(state.value(static_cast<MesoField>(f), m), 1000.0 * f + m);
    }
  }
}

TEST(StateLayout, KernelAndScalarReadOutAgreeOnTheStress) {
  // RveModel::refresh recomputes the stress from the fields with the scalar read-out; after a
  // kernel update it must give the kernel's assembled stress (to summation order).
  const RveModel model(MicroParameters{},
                       std::make_shared<const OrientationSet>(OrientationSet::quadrature(300, 2)));
  RveState state = model.isotropic_state(1e5);
  Eigen::Matrix3d step = Eigen::Matrix3d::Zero();
  step(2, 2) = -1e-4;
  step(0, 0) = step(1, 1) = 4e-5;
  step(0, 2) = step(2, 0) = 2e-5;
  for (int i = 0; i < 20; ++i) model.update(state, step);
  const Eigen::Matrix3d kernel = model.stress(state);
  RveState copy = state;
  model.refresh(copy);
  EXPECT_LT((model.stress(copy) - kernel).norm(), 1e-12 * kernel.norm());
  EXPECT_NEAR(copy.active_fraction, state.active_fraction, 1e-14);
}

}  // namespace
}  // namespace mesosph::micro
