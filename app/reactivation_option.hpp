#pragma once
// The --reactivation option of the commands that build an RVE outside a case file (element,
// bench micro): the names of micro.reactivation in a case file.

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "solver/micro/parameters.hpp"

namespace mesosph::app {

inline void add_reactivation_option(CLI::App* command, micro::Reactivation* reactivation) {
  // The names are micro::to_string's, which the case file also reads.
  static const std::map<std::string, micro::Reactivation> names = [] {
    std::map<std::string, micro::Reactivation> by_name;
    for (const micro::Reactivation rule :
         {micro::Reactivation::integrate_open_geometry, micro::Reactivation::recreate_from_lengths,
          micro::Reactivation::renew_failed}) {
      by_name.emplace(micro::to_string(rule), rule);
    }
    return by_name;
  }();
  std::string choices;
  for (const auto& [name, rule] : names) choices += (choices.empty() ? "" : " | ") + name;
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
