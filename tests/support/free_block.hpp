#pragma once
// A free block of elastic particles (n x n, times nz layers in 3D) on a jittered lattice, in
// random motion and random stress: every pair term of Eq. 5 differs, so that sums over pairs
// show any error in their terms or their bookkeeping.
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>

#include "solver/material/linear_elastic.hpp"
#include "solver/sph/scene.hpp"

namespace mesosph::testing {

template <int Dim>
sph::Scene<Dim> free_block(unsigned seed, int n = 12, int nz = Dim == 3 ? 6 : 1) {
  sph::Scene<Dim> scene;
  scene.sph.spacing = 0.01;
  scene.sph.viscosity_alpha = 0.5;
  scene.sph.viscosity_beta = 0.5;
  scene.material =
      std::make_shared<material::LinearElastic>(material::ElasticParameters{2000.0, 1e6, 0.3});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002), speed(-0.5, 0.5), s(-2000, 2000);
  auto& p = scene.particles;
  p.resize(static_cast<std::size_t>(n * n * nz));
  std::size_t k = 0;
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a, ++k) {
        sph::Vec<Dim> x;
        x[0] = a * 0.01 + jitter(rng);
        x[1] = b * 0.01 + jitter(rng);
        if constexpr (Dim == 3) x[2] = c * 0.01 + jitter(rng);
        p.position[k] = p.initial_position[k] = x;
        for (int d = 0; d < Dim; ++d) p.velocity[k][d] = speed(rng);
        sph::Mat3 st;
        st << s(rng), s(rng), s(rng), 0, s(rng), s(rng), 0, 0, s(rng);
        p.stress[k] = 0.5 * (st + st.transpose());
        p.density[k] = 2000.0 * (1.0 + 0.01 * jitter(rng) / 0.002);
        p.mass[k] = 2000.0 * std::pow(0.01, Dim);
        p.id[k] = static_cast<std::int64_t>(k);
      }
  scene.domain_min = sph::Vec<Dim>::Constant(-10.0);
  scene.domain_max = sph::Vec<Dim>::Constant(10.0);
  return scene;
}

}  // namespace mesosph::testing
