#pragma once
// The column as built: a whole number of particles of the case's spacing along each side. Where
// the spacing does not divide the column (Table 2's cell1183: 13 particles of 7.5 mm for a
// 100 mm column) the built column is shorter or longer than the case's Li and Hi, and [L], [H]
// and [t] are measured on the built one, so that a column at rest at its start has [L] = 0 and
// [H] = a.
#include "solver/scenario/case_config.hpp"

namespace mesosph::scenario {

struct ColumnLattice {
  int nx = 1, ny = 1, nz = 1;  // particles along x, y and (3D) z
  double length = 0.0;         // Li as built, nx dx
  double height = 0.0;         // Hi as built, ny dx
  double width = 0.0;          // nz dx in 3D, 0 in plane strain

  // True where the lattice fills the case's column to a millionth of a spacing.
  bool fills(const GeometryConfig& g, double dx) const;
};

// `dimension` is the scene's (2: plane strain, one particle across).
ColumnLattice column_lattice(const CaseConfig& config, int dimension);

}  // namespace mesosph::scenario
