#pragma once
// `mesosph element`: element tests of the 3D-H RVE (isotropic, drained triaxial, oedometer, shear).

#include <CLI/CLI.hpp>

namespace mesosph::app {

void register_element_command(CLI::App& app);

}  // namespace mesosph::app
