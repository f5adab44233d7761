#include "solver/scenario/column_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "solver/scenario/column_lattice.hpp"

namespace mesosph::scenario {

namespace {

// Lube et al. 2005 measure the run-out of the deposit, and the farthest particle may be one thrown
// ahead of it: a share of the mass measures the deposit alone. (Measured: the bulk's front grows
// with resolution as much as the farthest particle; docs/results.md, Collapses.)
template <int Dim>
double bulk_front(const sph::ParticleSet<Dim>& p, double half) {
  std::vector<std::pair<double, double>> x_mass(p.size());
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x_mass[i] = {p.position[i][0], p.mass[i]};
    total += p.mass[i];
  }
  std::sort(x_mass.begin(), x_mass.end());
  double behind = 0.0;
  for (const auto& [x, mass] : x_mass) {
    behind += mass;
    if (behind >= bulk_mass_fraction * total) return x + half;
  }
  return x_mass.empty() ? 0.0 : x_mass.back().first + half;
}

}  // namespace

template <int Dim>
ColumnMetrics measure_column(const CaseConfig& config, const sph::ParticleSet<Dim>& p, double t) {
  ColumnMetrics m;
  const auto& g = config.geometry;
  const double half = 0.5 * config.sph.spacing;
  // Normalised by the column as built (column_lattice.hpp).
  const ColumnLattice column = column_lattice(config, Dim);
  const double li = column.length;
  m.t = t;
  m.t_norm = t / std::sqrt(column.height / config.gravity);
  double front = -1e300, top = -1e300, back_top = 0.0, kinetic = 0.0;
  double mean_dx = 0.0, mean_v = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    front = std::max(front, p.position[i][0] + half);
    top = std::max(top, p.position[i][1] + half);
    if (p.position[i][0] < g.column_offset + 2.0 * half)
      back_top = std::max(back_top, p.position[i][1] + half);
    kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    mean_dx += p.position[i][0] - p.initial_position[i][0];
    mean_v += p.velocity[i][0];
  }
  m.front_x = front;
  m.height = top;
  m.L_norm = (front - g.column_offset - li) / li;
  m.bulk_front_x = bulk_front(p, half);
  m.L_bulk_norm = (m.bulk_front_x - g.column_offset - li) / li;
  m.H_norm = top / li;
  m.kinetic_energy = kinetic;
  if (config.kind == CaseKind::dam_break) {
    m.T = t * std::sqrt(2.0 * config.gravity / li);
    m.Z = (front - g.column_offset) / li;
    m.eta = back_top / column.height;
  }
  if (n > 0) {
    m.block_displacement = mean_dx / static_cast<double>(n);
    m.block_velocity = mean_v / static_cast<double>(n);
  }
  return m;
}

template <int Dim>
double failure_surface_angle_deg(const CaseConfig& config, const sph::ParticleSet<Dim>& p,
                                 double threshold) {
  // For each initial row, the outermost particle that stayed put marks the failure surface.
  const double dx = config.sph.spacing;
  std::map<long, double> edge;  // row -> largest initial x of an unmoved particle
  for (std::size_t i = 0; i < p.size(); ++i) {
    if ((p.position[i] - p.initial_position[i]).norm() > threshold) continue;
    const long row = std::lround(p.initial_position[i][1] / dx - 0.5);
    auto it = edge.find(row);
    if (it == edge.end() || p.initial_position[i][0] > it->second)
      edge[row] = p.initial_position[i][0];
  }
  if (edge.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  // Least-squares line x = a + b y through the edge points; angle of the surface from horizontal.
  double sy = 0, sx = 0, syy = 0, sxy = 0;
  const double k = static_cast<double>(edge.size());
  for (const auto& [row, x] : edge) {
    const double y = (static_cast<double>(row) + 0.5) * dx;
    sy += y;
    sx += x;
    syy += y * y;
    sxy += x * y;
  }
  const double b = (k * sxy - sx * sy) / (k * syy - sy * sy);
  return std::atan2(1.0, -b) * 180.0 / std::numbers::pi;
}

template ColumnMetrics measure_column<2>(const CaseConfig&, const sph::ParticleSet<2>&, double);
template ColumnMetrics measure_column<3>(const CaseConfig&, const sph::ParticleSet<3>&, double);
template double failure_surface_angle_deg<2>(const CaseConfig&, const sph::ParticleSet<2>&, double);
template double failure_surface_angle_deg<3>(const CaseConfig&, const sph::ParticleSet<3>&, double);

}  // namespace mesosph::scenario
