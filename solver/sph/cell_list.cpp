#include "solver/sph/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mesosph::sph {

namespace {

// Widens [lo, hi] to take in p, if it is finite (a non-finite point is caught by the stability
// check).
template <int Dim>
void widen_box(Vec<Dim>& lo, Vec<Dim>& hi, const Vec<Dim>& p) {
  if (!p.allFinite()) return;
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

template <int Dim>
constexpr Vec<Dim> empty_lo() {
  return Vec<Dim>::Constant(std::numeric_limits<double>::max());
}
template <int Dim>
constexpr Vec<Dim> empty_hi() {
  return Vec<Dim>::Constant(std::numeric_limits<double>::lowest());
}

}  // namespace

template <int Dim>
typename CellList<Dim>::Grid CellList<Dim>::grid_for(Vec<Dim> lo, Vec<Dim> hi) const {
  if (lo[0] > hi[0]) lo = hi = Vec<Dim>::Zero();
  Grid grid{lo, {}};
  for (int d = 0; d < Dim; ++d) {
    // Cap the grid so that a stray particle cannot make it huge; border cells absorb it.
    const double span = std::min((hi[d] - lo[d]) * inv_cell_size_, 1.0e6);
    grid.counts[d] = static_cast<int>(std::floor(span)) + 1;
  }
  return grid;
}

template <int Dim>
std::uint32_t CellList<Dim>::cell_of(const Vec<Dim>& x) const {
  std::size_t cell = 0;
  for (int d = Dim - 1; d >= 0; --d) {
    const int c = std::clamp(coordinate(x[d], d), 0, counts_[d] - 1);
    cell = cell * counts_[d] + c;
  }
  return static_cast<std::uint32_t>(cell);
}

template <int Dim>
void CellList<Dim>::build(std::span<const Vec<Dim>> points, double cell_size, int reach,
                          std::span<const std::uint32_t> movable) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("CellList: cell size must be positive");
  if (reach < 1) throw std::invalid_argument("CellList: reach must be at least 1");
  reach_ = reach;
  const std::size_t n = points.size();
  sorted_index_.resize(n);
  sorted_position_.resize(n);
  cell_of_.resize(n);
  movable_.assign(movable.begin(), movable.end());
  movable_place_.resize(movable_.size());
  movable_cell_.resize(movable_.size());
  if (n == 0) {
    cell_start_.assign(1, 0);
    return;
  }
  // The box of the points that stay, kept for move(), widened to all of them.
  constexpr std::uint32_t stays = std::numeric_limits<std::uint32_t>::max();
  slot_.assign(movable_.empty() ? 0 : n, stays);
  for (std::size_t q = 0; q < movable_.size(); ++q)
    slot_.at(movable_[q]) = static_cast<std::uint32_t>(q);
  fixed_lo_ = empty_lo<Dim>();
  fixed_hi_ = empty_hi<Dim>();
  for (std::size_t i = 0; i < n; ++i)
    if (slot_.empty() || slot_[i] == stays) widen_box<Dim>(fixed_lo_, fixed_hi_, points[i]);
  Vec<Dim> lo = fixed_lo_, hi = fixed_hi_;
  for (const std::uint32_t i : movable_) widen_box<Dim>(lo, hi, points[i]);
  inv_cell_size_ = 1.0 / cell_size;
  const Grid grid = grid_for(lo, hi);
  origin_ = grid.origin;
  counts_ = grid.counts;
  std::size_t cells = 1;
  for (int d = 0; d < Dim; ++d) cells *= static_cast<std::size_t>(counts_[d]);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = cell_of(points[i]);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = fill[cell_of_[i]]++;
    sorted_index_[k] = static_cast<std::uint32_t>(i);
    sorted_position_[k] = points[i];
    if (!slot_.empty() && slot_[i] != stays) {
      movable_place_[slot_[i]] = k;
      movable_cell_[slot_[i]] = cell_of_[i];
    }
  }
}

template <int Dim>
bool CellList<Dim>::move(std::span<const Vec<Dim>> points) {
  if (points.size() != sorted_index_.size()) return false;
  Vec<Dim> lo = fixed_lo_, hi = fixed_hi_;
  for (const std::uint32_t i : movable_) widen_box<Dim>(lo, hi, points[i]);
  // The grid a new build would make: the same origin and the same counts, or a build it is.
  const Grid grid = grid_for(lo, hi);
  if (grid.origin != origin_ || grid.counts != counts_) return false;
  for (std::size_t q = 0; q < movable_.size(); ++q)
    if (cell_of(points[movable_[q]]) != movable_cell_[q]) return false;
  for (std::size_t q = 0; q < movable_.size(); ++q)
    sorted_position_[movable_place_[q]] = points[movable_[q]];
  return true;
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
