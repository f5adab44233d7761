#pragma once
// The --reactivation option of the commands that build an RVE outside a case file (element,
// bench micro): the names of micro.reactivation in a case file.

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "solver/micro/parameters.hpp"

namespace mesosph::app {

inline void add_reactivation_option(CLI::App* command, micro::Reactivation* reactivation) {
  static const std::map<std::string, micro::Reactivation> names = {
      {"integrate_open_geometry", micro::Reactivation::integrate_open_geometry},
      {"recreate_from_lengths", micro::Reactivation::recreate_from_lengths},
      {"renew_failed", micro::Reactivation::renew_failed}};
  const std::string choices = "integrate_open_geometry | recreate_from_lengths | renew_failed";
  const CLI::Validator known(
      [choices](std::string& value) {
        return names.count(value) != 0 ? std::string() : "'" + value + "' is not one of " + choices;
      },
      "");
  command
      ->add_option_function<std::string>(
          "--reactivation",
          [reactivation](const std::string& value) { *reactivation = names.at(value); },
          "how a failed meso-structure comes back (as micro.reactivation): " + choices)
      ->check(known)
      ->default_str(micro::to_string(*reactivation));
}

}  // namespace mesosph::app
