#pragma once
// The 3D-H model's options for the commands that build an RVE outside a case file (element,
// bench micro): --reactivation and --label take the names of micro.reactivation and micro.label
// in a case file.

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <map>
#include <string>

#include "solver/micro/parameters.hpp"

namespace mesosph::app {

// An option whose values are the micro::to_string names of `choices`, which the case file
// also reads; anything else is refused with the list.
template <typename Choice>
void add_micro_choice_option(CLI::App* command, const std::string& name, Choice* value,
                             std::initializer_list<Choice> choices, const std::string& what) {
  std::map<std::string, Choice> names;
  for (const Choice choice : choices) names.emplace(micro::to_string(choice), choice);
  std::string listed;
  for (const auto& [text, choice] : names) listed += (listed.empty() ? "" : " | ") + text;
  const CLI::Validator known(
      [names, listed](std::string& text) {
        return names.count(text) != 0 ? std::string() : "'" + text + "' is not one of " + listed;
      },
      "");
  command
      ->add_option_function<std::string>(
          name, [value, names](const std::string& text) { *value = names.at(text); },
          what + ": " + listed)
      ->check(known)
      ->default_str(micro::to_string(*value));
}

inline void add_reactivation_option(CLI::App* command, micro::Reactivation* reactivation) {
  add_micro_choice_option(command, "--reactivation", reactivation,
                          {micro::Reactivation::renew_at_void_ratio, micro::Reactivation::paper,
                           micro::Reactivation::recreate_from_lengths},
                          "how a failed meso-structure comes back (as micro.reactivation)");
}

inline void add_failure_label_option(CLI::App* command, micro::FailureLabel* label) {
  add_micro_choice_option(
      command, "--label", label,
      {micro::FailureLabel::per_mesostructure, micro::FailureLabel::per_hexagon},
      "what an open hexagon removes from the stress (as micro.label)");
}

}  // namespace mesosph::app
