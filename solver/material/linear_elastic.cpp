#include "solver/material/linear_elastic.hpp"

#include <cmath>

namespace mesosph::material {

void LinearElastic::update_stress(const StressUpdateInput& in, std::span<Mat3> stress) {
  for (std::size_t i = 0; i < stress.size(); ++i)
    stress[i] += hooke_increment(p_, in.strain_increment[i]);
}

double LinearElastic::wave_speed(double density) const {
  return std::sqrt(p_.p_wave_modulus() / density);
}

}  // namespace mesosph::material
