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
  // Bins `points`; cells have edge `cell_size` (>= the search radius of later queries).
  void build(std::span<const Vec<Dim>> points, double cell_size);

  // Calls visit(j, x_j) for every binned point j within `radius` (< cell_size) of x, j in the
  // original numbering. Points at distance exactly 0 are included (the caller skips itself).
  template <class Visitor>
  void for_each_within(const Vec<Dim>& x, double radius, Visitor&& visit) const {
    if (sorted_index_.empty()) return;
    std::array<int, Dim> c;
    for (int d = 0; d < Dim; ++d) c[d] = coordinate(x[d], d);
    const double r2 = radius * radius;
    if constexpr (Dim == 2) {
      for (int cy = c[1] - 1; cy <= c[1] + 1; ++cy) {
        if (cy < 0 || cy >= counts_[1]) continue;
        // Cells adjacent in x are contiguous in the sorted order: scan them as one range.
        const int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, counts_[0] - 1);
        if (x0 > x1) continue;
        const std::size_t row = static_cast<std::size_t>(cy) * counts_[0];
        scan(cell_start_[row + x0], cell_start_[row + x1 + 1], x, r2, visit);
      }
    } else {
      for (int cz = c[2] - 1; cz <= c[2] + 1; ++cz) {
        if (cz < 0 || cz >= counts_[2]) continue;
        for (int cy = c[1] - 1; cy <= c[1] + 1; ++cy) {
          if (cy < 0 || cy >= counts_[1]) continue;
          const int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, counts_[0] - 1);
          if (x0 > x1) continue;
          const std::size_t row = (static_cast<std::size_t>(cz) * counts_[1] + cy) * counts_[0];
          scan(cell_start_[row + x0], cell_start_[row + x1 + 1], x, r2, visit);
        }
      }
    }
  }

  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  int coordinate(double x, int d) const {
    // Points outside the binned box map to the border cells (never out of range).
    const double s = (x - origin_[d]) * inv_cell_size_;
    if (!(s >= 0.0)) return s < 0.0 ? -1 : 0;  // NaN maps to cell 0
    return static_cast<int>(std::min(s, 1.0e7));
  }

  template <class Visitor>
  void scan(std::uint32_t begin, std::uint32_t end, const Vec<Dim>& x, double r2,
            Visitor& visit) const {
    for (std::uint32_t k = begin; k < end; ++k) {
      const Vec<Dim>& y = sorted_position_[k];
      if ((x - y).squaredNorm() < r2) visit(sorted_index_[k], y);
    }
  }

  Vec<Dim> origin_ = Vec<Dim>::Zero();
  double inv_cell_size_ = 1.0;
  std::array<int, Dim> counts_{};
  std::vector<std::uint32_t> cell_start_;    // size cells + 1
  std::vector<std::uint32_t> sorted_index_;  // original index of the k-th sorted point
  std::vector<Vec<Dim>> sorted_position_;    // positions in sorted order
  std::vector<std::uint32_t> cell_of_;       // scratch: cell of each point
};

}  // namespace mesosph::sph
