#include "solver/micro/mesostructure.hpp"

#include <cmath>

#include "solver/micro/rve.hpp"

namespace mesosph::micro {

double virgin_volume(double alpha0, double volume_polyhedron) {
  const double s = std::sin(alpha0), c = std::cos(alpha0);
  const double l1 = 2.0 * (1.0 + 2.0 * c), l2 = 4.0 * s;
  const double polyhedron = l2 * l2 * (l1 + 4.0) / 6.0;  // = 16/3 s^2 (3 + 2c)
  return volume_polyhedron * polyhedron + (1.0 - volume_polyhedron) * l1 * l2 * l2;
}

MesoVirial mesostructure_virial(const double* fields, int m, const MesoConstants& k) {
  const auto at = [&](MesoField f) { return fields[meso_index(f, m)]; };
  MesoVirial out;
  const double ln = at(MesoField::l_n), lt = at(MesoField::l_t), lw = at(MesoField::l_w);
  out.a = hexagon_forces(at(MesoField::a_overlap_inclined), at(MesoField::a_overlap_vertical),
                         at(MesoField::a_sin_alpha), at(MesoField::a_cos_alpha),
                         at(MesoField::a_tangential), k.hexagon);
  out.b = hexagon_forces(at(MesoField::b_overlap_inclined), at(MesoField::b_overlap_vertical),
                         at(MesoField::b_sin_alpha), at(MesoField::b_cos_alpha),
                         at(MesoField::b_tangential), k.hexagon);
  const double label = k.label_per_mesostructure;
  out.weight_a = out.a.contributing * (1.0 - label + label * out.b.contributing);
  out.weight_b = out.b.contributing * (1.0 - label + label * out.a.contributing);
  const double kn = k.hexagon.kn;
  const double apex = 2.0 - ln > 0.0 ? kn * (2.0 - ln) * ln : 0.0;
  const double pair_t = 2.0 - lt > 0.0 ? 2.0 * kn * (2.0 - lt) * lt : 0.0;
  const double pair_w = 2.0 - lw > 0.0 ? 2.0 * kn * (2.0 - lw) * lw : 0.0;
  out.nn = out.weight_a * out.a.axial_virial + out.weight_b * out.b.axial_virial + apex;
  out.tt = out.weight_a * out.a.lateral_virial + pair_t;
  out.ww = out.weight_b * out.b.lateral_virial + pair_w;
  const double polyhedron = lt * lw * (ln + out.a.d_vertical + out.b.d_vertical) * (1.0 / 6.0);
  out.volume = k.volume_scale *
               (k.volume_polyhedron * polyhedron + (1.0 - k.volume_polyhedron) * ln * lt * lw);
  return out;
}

}  // namespace mesosph::micro
