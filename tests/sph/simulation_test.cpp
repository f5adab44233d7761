// Pairwise forces conserve momentum; results do not depend on the thread count; a particle whose
// density runs away stops the run.
#include "solver/sph/simulation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <vector>

#include "solver/material/linear_elastic.hpp"
#include "solver/sph/instability.hpp"
#include "solver/sph/kernel.hpp"
#include "tests/support/free_block.hpp"

namespace mesosph::sph {
namespace {

using testing::free_block;

template <int Dim>
Vec<Dim> momentum(const ParticleSet<Dim>& p) {
  Vec<Dim> m = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity[i];
  return m;
}

template <int Dim>
void check_momentum_conservation() {
  Simulation<Dim> sim(free_block<Dim>(7));
  const Vec<Dim> before = momentum(sim.scene().particles);
  double scale = 0.0;
  for (std::size_t i = 0; i < sim.scene().particles.size(); ++i)
    scale += sim.scene().particles.mass[i] * sim.scene().particles.velocity[i].norm();
  for (int s = 0; s < 20; ++s) sim.step();
  const Vec<Dim> after = momentum(sim.scene().particles);
  // Velocities changed a lot (the stresses are random), the total momentum did not.
  double change = 0.0;
  for (std::size_t i = 0; i < sim.scene().particles.size(); ++i)
    change += sim.scene().particles.acceleration[i].norm();
  EXPECT_GT(change, 1.0);
  EXPECT_LT((after - before).norm(), 1e-12 * scale);
}

TEST(Simulation, PairwiseForcesConserveMomentum2D) {
  check_momentum_conservation<2>();
}
TEST(Simulation, PairwiseForcesConserveMomentum3D) {
  check_momentum_conservation<3>();
}

TEST(Simulation, ResultsDoNotDependOnTheThreadCount) {
  const int max_threads = omp_get_max_threads();
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Simulation<2> sim(free_block<2>(11));
    for (int s = 0; s < 30; ++s) sim.step();
    return sim.scene().particles;
  };
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(max_threads);
  double worst = 0.0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    worst = std::max(worst, (one.position[i] - two.position[i]).norm());
    worst = std::max(worst, (one.stress[i] - two.stress[i]).norm() * 1e-9);
  }
  EXPECT_LE(worst, 1e-15);
}

TEST(Simulation, VerletSkinFindsEveryPairOfTheSupport) {
  // The block's particles move at up to 5 m/s, several times the skin of 0.2 h in 120 steps,
  // and their pairs cross the support: the candidates of one search serve several steps and
  // are renewed many times, and the pairs each step uses must still be all those within 2h.
  // Only the order of the sums may differ from a search at every step.
  auto run = [](double skin) {
    Scene<2> scene = free_block<2>(13);
    for (auto& v : scene.particles.velocity) v *= 10.0;  // pairs cross the support often
    scene.sph.neighbour_skin = skin;
    Simulation<2> sim(scene);
    for (int s = 0; s < 120; ++s) sim.step();
    return std::make_pair(sim.scene().particles, sim.neighbour_searches());
  };
  const auto [every, searches_every] = run(0.0);
  const auto [skin, searches_skin] = run(0.2);
  EXPECT_EQ(searches_every, 120u);
  EXPECT_GE(searches_skin, 2u);
  EXPECT_LE(searches_skin, 40u);
  double worst = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < every.size(); ++i) {
    worst = std::max(worst, (every.position[i] - skin.position[i]).norm());
    moved = std::max(moved, (every.position[i] - every.initial_position[i]).norm());
  }
  std::printf("largest displacement %.3g m, largest difference %.3g m, %llu searches\n", moved,
              worst, static_cast<unsigned long long>(searches_skin));
  EXPECT_GT(moved, 0.2 * 1.3 * 0.01);  // beyond the skin: the candidates had to be renewed
  EXPECT_LT(worst, 1e-12);
}

TEST(Simulation, WallParticlesAreWettedExactlyWhileMaterialIsInTheirSupportAndOnlyMovingWallsMove) {
  // A block sliding along a floor ten times its length, beside a wall that moves: at every step
  // the dummies flagged wetted are those with a material particle within 2h of them (a scan of
  // all pairs), though the extrapolation visits only the dummies with pairs, and those the block
  // has left behind are dry again; the moving wall's dummies advance by its velocity and the
  // floor's stay.
  Scene<2> scene = free_block<2>(17, 8);
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    scene.particles.position[i].y() += 0.005;
    scene.particles.velocity[i] = Vec<2>(3.0, 0.0);  // it slides, unstressed, on free slip
    scene.particles.stress[i].setZero();
  }
  Wall<2> floor, gate;
  floor.name = "floor";
  floor.normal = Vec<2>(0.0, 1.0);
  gate.name = "gate";
  gate.normal = Vec<2>(-1.0, 0.0);
  gate.origin = Vec<2>(1.0, 0.0);
  gate.velocity = Vec<2>(0.0, 1.0);
  scene.walls = {floor, gate};
  auto& w = scene.wall_particles;
  w.volume = 1e-4;
  for (int b = 0; b < 3; ++b)
    for (int a = -10; a < 100; ++a) {
      w.position.push_back(Vec<2>(a * 0.01, -(b + 0.5) * 0.01));
      w.wall.push_back(0);
    }
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 10; ++a) {
      w.position.push_back(Vec<2>(1.0 + (b + 0.5) * 0.01, a * 0.01));
      w.wall.push_back(1);
    }
  const double support = CubicSplineKernel<2>(scene.sph.smoothing_length()).support_radius();
  Simulation<2> sim(scene);
  const auto& dummies = sim.scene().wall_particles;
  std::vector<std::uint8_t> last(dummies.size(), 0);
  int smallest = 1 << 30, dried = 0;
  for (int step = 0; step < 400; ++step) {
    const auto& x = sim.scene().particles.position;
    std::vector<std::uint8_t> expected(dummies.size(), 0);
    for (std::size_t k = 0; k < dummies.size(); ++k)
      for (const Vec<2>& xi : x)
        if ((xi - dummies.position[k]).norm() < support) expected[k] = 1;
    const std::vector<Vec<2>> before = dummies.position;
    const double dt = sim.step();
    int wetted = 0;
    for (std::size_t k = 0; k < dummies.size(); ++k) {
      ASSERT_EQ(dummies.wetted[k], expected[k]) << "dummy " << k << " at step " << step;
      wetted += dummies.wetted[k];
      dried += last[k] && !dummies.wetted[k];
      const Vec<2> moved =
          dummies.wall[k] == 1 ? Vec<2>(before[k] + dt * gate.velocity) : before[k];
      ASSERT_EQ(dummies.position[k], moved) << "dummy " << k << " at step " << step;
    }
    last = dummies.wetted;
    smallest = std::min(smallest, wetted);
  }
  const double slid = sim.scene().particles.position[0].x() - scene.particles.position[0].x();
  std::printf("the block slid %.3g m; %d times a dummy went dry\n", slid, dried);
  EXPECT_GT(slid, 0.1);     // more than its length
  EXPECT_GE(smallest, 15);  // its first layer wets two layers of the floor all along
  EXPECT_GE(dried, 15);     // and the dummies it left behind went dry
}

TEST(Simulation, AMovingWallKeepsItsCellsAndCandidatesWhileItsDummiesStayInThemWithTheSameBits) {
  // A gate rising at 1 m/s beside a block in random motion, with a Verlet skin: its dummies move
  // within their cells for most steps, and the wall's candidates serve until the gate has risen
  // half the skin. Against a twin whose wall cells and candidates are found again at every step,
  // every particle field is the same to the bit, and the wetted flags are those of a scan of
  // all pairs (the dummies rising from below the floor into the block's support included).
  Scene<3> scene = free_block<3>(23, 8, 4);
  scene.sph.neighbour_skin = 0.3;
  Wall<3> floor, gate;
  floor.name = "floor";
  floor.normal = Vec<3>(0.0, 1.0, 0.0);
  gate.name = "gate";
  gate.normal = Vec<3>(-1.0, 0.0, 0.0);
  gate.origin = Vec<3>(0.08, 0.0, 0.0);
  gate.velocity = Vec<3>(0.0, 1.0, 0.0);
  scene.walls = {floor, gate};
  auto& w = scene.wall_particles;
  w.volume = 1e-6;
  for (int c = -3; c < 7; ++c)
    for (int b = 0; b < 3; ++b)
      for (int a = -5; a < 15; ++a) {
        w.position.push_back(Vec<3>(a * 0.01, -0.03 - (b + 0.5) * 0.01, c * 0.01));
        w.wall.push_back(0);
      }
  for (int c = -3; c < 7; ++c)
    for (int b = 0; b < 3; ++b)
      for (int a = -5; a < 15; ++a) {  // above the floor's lowest row, as a scene's gate is
        w.position.push_back(Vec<3>(0.085 + (b + 0.5) * 0.01, a * 0.01 + 0.003, c * 0.01));
        w.wall.push_back(1);
      }
  const double support = CubicSplineKernel<3>(scene.sph.smoothing_length()).support_radius();
  Simulation<3> sim(scene), twin(scene);
  const int steps = 300;
  int gate_wetted_late = 0;
  for (int step = 0; step < steps; ++step) {
    const auto& dummies = sim.scene().wall_particles;
    std::vector<std::uint8_t> expected(dummies.size(), 0);
    for (std::size_t k = 0; k < dummies.size(); ++k)
      for (const Vec<3>& xi : sim.scene().particles.position)
        if ((xi - dummies.position[k]).norm() < support) expected[k] = 1;
    twin.rebuild_neighbour_lists_next_step();
    sim.step();
    twin.step();
    const auto& p = sim.scene().particles;
    const auto& q = twin.scene().particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p.position[i], q.position[i]) << "particle " << i << " at step " << step;
      ASSERT_EQ(p.velocity[i], q.velocity[i]) << "particle " << i << " at step " << step;
      ASSERT_EQ(p.density[i], q.density[i]) << "particle " << i << " at step " << step;
      ASSERT_EQ(p.stress[i], q.stress[i]) << "particle " << i << " at step " << step;
    }
    for (std::size_t k = 0; k < dummies.size(); ++k) {
      ASSERT_EQ(dummies.wetted[k], expected[k]) << "dummy " << k << " at step " << step;
      gate_wetted_late += step > steps / 2 && dummies.wall[k] == 1 && dummies.wetted[k];
    }
  }
  std::printf("wall cells built %llu times in %d steps (twin: %llu)\n",
              static_cast<unsigned long long>(sim.wall_cell_builds()), steps,
              static_cast<unsigned long long>(twin.wall_cell_builds()));
  EXPECT_EQ(twin.wall_cell_builds(), static_cast<std::uint64_t>(steps));
  EXPECT_LT(sim.wall_cell_builds(), static_cast<std::uint64_t>(steps / 5));
  EXPECT_GT(gate_wetted_late, 0);  // the gate is in reach of the block all along
}

// Linear elasticity whose particles all say their tangent carries no wave (an RVE with every
// contact open): the time step then follows the viscosity's share of the signal speed.
class NoTangent final : public material::Material {
 public:
  explicit NoTangent(material::ElasticParameters p) : elastic_(p) {}
  std::string name() const override { return "no_tangent"; }
  double reference_density() const override { return elastic_.reference_density(); }
  void update_stress(const material::StressUpdateInput& in, std::span<Mat3> stress) override {
    elastic_.update_stress(in, stress);
  }
  double wave_speed(double density) const override { return elastic_.wave_speed(density); }
  double time_step_wave_speed(std::size_t, double) const override { return 0.0; }

 private:
  material::LinearElastic elastic_;
};

TEST(Simulation, TimeStepTakesTheParticlesOwnWaveSpeedAndAtLeastTheViscousShare) {
  // At rest, dt = cfl h / max c. A particle without tangent still has the viscosity of Eq. 6 at
  // its sound speed: Monaghan's 0.6 alpha c then sets the step, 1 / (0.6 alpha) times longer.
  Scene<2> elastic = free_block<2>(3);
  for (auto& v : elastic.particles.velocity) v.setZero();
  Scene<2> open = elastic;
  open.material = std::make_shared<NoTangent>(material::ElasticParameters{2000.0, 1e6, 0.3});
  Simulation<2> a(elastic), b(open);
  const double dt_elastic = a.step(), dt_open = b.step();
  double c_max = 0.0;
  for (double rho : elastic.particles.density)
    c_max = std::max(c_max, elastic.material->wave_speed(rho));
  const double h = elastic.sph.smoothing_length();
  EXPECT_NEAR(dt_elastic, elastic.sph.cfl * h / c_max, 1e-12 * dt_elastic);
  EXPECT_NEAR(dt_open / dt_elastic, 1.0 / (0.6 * elastic.sph.viscosity_alpha), 1e-9);
}

TEST(Simulation, StopsWhereAParticlesDensityRunsAway) {
  // Below sph.density_floor (2 % of the reference by default) a particle's density has run away,
  // not dilated: the step that finds it stops the run, naming the particle and the way out.
  const auto quantity_after_a_step = [](double density_ratio, double floor) -> std::string {
    Scene<2> scene = free_block<2>(5);
    scene.sph.density_floor = floor;
    scene.particles.density[37] = density_ratio * 2000.0;
    Simulation<2> sim(scene);
    try {
      sim.step();
    } catch (const InstabilityError& e) {
      if (e.quantity() == "runaway density") {
        EXPECT_EQ(e.particle(), 37);
        EXPECT_NE(std::string(e.what()).find("of the reference, below sph.density_floor = 0.02"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("sph.continuity = \"volume\""), std::string::npos)
            << e.what();
      }
      return e.quantity();
    }
    return "";
  };
  EXPECT_EQ(quantity_after_a_step(0.01, 0.02), "runaway density");
  EXPECT_NE(quantity_after_a_step(0.03, 0.02), "runaway density");
  EXPECT_NE(quantity_after_a_step(0.01, 0.0), "runaway density");  // the check off
}

}  // namespace
}  // namespace mesosph::sph
