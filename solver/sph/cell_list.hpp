#pragma once
// Cell-linked-list neighbour search (O(N)): particles are binned into cubic cells of edge >= the
// kernel support, sorted by cell with a counting sort, and each query scans the 3^Dim cells around
// a point. The sorted copy of the positions keeps the inner loop on contiguous memory.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/sph/vector_types.hpp"

namespace mesosph::sph {

template <int Dim>
class CellList {
 public:
  // Bins `points`; cells have edge `cell_size`, and queries scan `reach` cells on each side of
  // the point's cell (cell_size * reach >= the search radius of later queries).
  // `movable` (indices into points) names the points that move() may later move.
  void build(std::span<const Vec<Dim>> points, double cell_size, int reach = 1,
             std::span<const std::uint32_t> movable = {});

  // Takes the movable points' new positions into the sorted copy, the other points being where
  // the build saw them, if a new build would give the same grid and put every point in the
  // cell it is in now: the order is then the one a new build gives. Returns false, and changes
  // nothing, when it would not (a movable point crossed into another cell, or moved the box of
  // all points); the caller then builds.
  bool move(std::span<const Vec<Dim>> points);

  // Calls visit(j, x_j) for every binned point j within `radius` (<= cell_size * reach) of x, j in
  // the original numbering. Points at distance exactly 0 are included (the caller skips itself).
  template <class Visitor>
  void for_each_within(const Vec<Dim>& x, double radius, Visitor&& visit) const {
    for_each_sorted_within(x, radius,
                           [&](std::uint32_t k, const Vec<Dim>& y) { visit(sorted_index_[k], y); });
  }

  // As for_each_within, but j is the point's place in the sorted order (order()[j] is its
  // original index). Points come in a fixed order: by cell row, then along the row.
  template <class Visitor>
  void for_each_sorted_within(const Vec<Dim>& x, double radius, Visitor&& visit) const {
    const double r2 = radius * radius;
    for_each_candidate_range(x, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) {
        const Vec<Dim>& y = sorted_position_[k];
        if ((x - y).squaredNorm() < r2) visit(k, y);
      }
    });
  }

  // Calls visit(begin, end) for the ranges [begin, end) of the sorted order that hold the
  // candidates around x: the points of the (2 reach + 1)^Dim cells around it, in the order above.
  template <class Visitor>
  void for_each_candidate_range(const Vec<Dim>& x, Visitor&& visit) const {
    if (sorted_index_.empty()) return;
    std::array<int, Dim> c;
    for (int d = 0; d < Dim; ++d) c[d] = coordinate(x[d], d);
    // Cells adjacent in x are contiguous in the sorted order: each row is one range.
    const int x0 = std::max(c[0] - reach_, 0), x1 = std::min(c[0] + reach_, counts_[0] - 1);
    if (x0 > x1) return;
    const int z0 = Dim == 3 ? std::max(c[Dim - 1] - reach_, 0) : 0;
    const int z1 = Dim == 3 ? std::min(c[Dim - 1] + reach_, counts_[Dim - 1] - 1) : 0;
    const int y0 = std::max(c[1] - reach_, 0), y1 = std::min(c[1] + reach_, counts_[1] - 1);
    for (int cz = z0; cz <= z1; ++cz) {
      for (int cy = y0; cy <= y1; ++cy) {
        const std::size_t row = (static_cast<std::size_t>(cz) * counts_[1] + cy) * counts_[0];
        visit(cell_start_[row + x0], cell_start_[row + x1 + 1]);
      }
    }
  }

  // Takes the points' new positions into the sorted copy, keeping the order and the cells of the
  // last build (the points must be the same, in the same numbering).
  void refresh(std::span<const Vec<Dim>> points);

  // Original index of the k-th point in the sorted order, and the points in that order.
  std::span<const std::uint32_t> order() const { return sorted_index_; }
  std::span<const Vec<Dim>> sorted_positions() const { return sorted_position_; }

  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  // The grid a build makes for points whose finite ones span [lo, hi].
  struct Grid {
    Vec<Dim> origin;
    std::array<int, Dim> counts;
  };
  Grid grid_for(Vec<Dim> lo, Vec<Dim> hi) const;
  std::uint32_t cell_of(const Vec<Dim>& x) const;

  int coordinate(double x, int d) const {
    // Points outside the binned box map to the border cells (never out of range).
    const double s = (x - origin_[d]) * inv_cell_size_;
    if (!(s >= 0.0)) return s < 0.0 ? -1 : 0;  // NaN maps to cell 0
    return static_cast<int>(std::min(s, 1.0e7));
  }

  Vec<Dim> origin_ = Vec<Dim>::Zero();
  double inv_cell_size_ = 1.0;
  int reach_ = 1;
  std::array<int, Dim> counts_{};
  std::vector<std::uint32_t> cell_start_;    // size cells + 1
  std::vector<std::uint32_t> sorted_index_;  // original index of the k-th sorted point
  std::vector<Vec<Dim>> sorted_position_;    // positions in sorted order
  std::vector<std::uint32_t> cell_of_;       // scratch: cell of each point
  // For move(): the box of the points that stay, and each movable point's index, place in the
  // sorted order and cell.
  Vec<Dim> fixed_lo_ = Vec<Dim>::Zero(), fixed_hi_ = Vec<Dim>::Zero();
  std::vector<std::uint32_t> movable_, movable_place_, movable_cell_;
  std::vector<std::uint32_t> slot_;  // scratch: each point's place in movable_, or none
};

}  // namespace mesosph::sph
