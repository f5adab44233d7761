#include "solver/scenario/column_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace mesosph::scenario {

ColumnLattice column_lattice(const CaseConfig& config, int dimension) {
  const auto& g = config.geometry;
  const double dx = config.sph.spacing;
  auto count = [dx](double side) { return std::max(1, static_cast<int>(std::lround(side / dx))); };
  ColumnLattice c;
  c.nx = count(g.column_length);
  c.ny = count(g.column_height);
  c.nz = dimension == 3 ? count(g.column_width) : 1;
  c.length = c.nx * dx;
  c.height = c.ny * dx;
  c.width = dimension == 3 ? c.nz * dx : 0.0;
  return c;
}

bool ColumnLattice::fills(const GeometryConfig& g, double dx) const {
  const double tolerance = 1e-6 * dx;
  return std::abs(length - g.column_length) <= tolerance &&
         std::abs(height - g.column_height) <= tolerance;
}

}  // namespace mesosph::scenario
