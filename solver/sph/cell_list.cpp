#include "solver/sph/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mesosph::sph {

template <int Dim>
void CellList<Dim>::build(std::span<const Vec<Dim>> points, double cell_size, int reach) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("CellList: cell size must be positive");
  if (reach < 1) throw std::invalid_argument("CellList: reach must be at least 1");
  reach_ = reach;
  const std::size_t n = points.size();
  sorted_index_.resize(n);
  sorted_position_.resize(n);
  cell_of_.resize(n);
  if (n == 0) {
    cell_start_.assign(1, 0);
    return;
  }
  Vec<Dim> lo = Vec<Dim>::Constant(std::numeric_limits<double>::max());
  Vec<Dim> hi = Vec<Dim>::Constant(std::numeric_limits<double>::lowest());
  for (const auto& p : points) {
    if (!p.allFinite()) continue;  // a non-finite point is caught by the stability check
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lo[0] > hi[0]) lo = hi = Vec<Dim>::Zero();
  origin_ = lo;
  inv_cell_size_ = 1.0 / cell_size;
  std::size_t cells = 1;
  for (int d = 0; d < Dim; ++d) {
    // Cap the grid so that a stray particle cannot make it huge; border cells absorb it.
    const double span = std::min((hi[d] - lo[d]) * inv_cell_size_, 1.0e6);
    counts_[d] = static_cast<int>(std::floor(span)) + 1;
    cells *= static_cast<std::size_t>(counts_[d]);
  }
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t cell = 0;
    for (int d = Dim - 1; d >= 0; --d) {
      const int c = std::clamp(coordinate(points[i][d], d), 0, counts_[d] - 1);
      cell = cell * counts_[d] + c;
    }
    cell_of_[i] = static_cast<std::uint32_t>(cell);
    ++cell_start_[cell + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = fill[cell_of_[i]]++;
    sorted_index_[k] = static_cast<std::uint32_t>(i);
    sorted_position_[k] = points[i];
  }
}

template <int Dim>
void CellList<Dim>::refresh(std::span<const Vec<Dim>> points) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(sorted_index_.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) sorted_position_[k] = points[sorted_index_[k]];
}

template class CellList<2>;
template class CellList<3>;

}  // namespace mesosph::sph
