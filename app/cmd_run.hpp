#pragma once
#include <CLI/CLI.hpp>

namespace mesosph::app {
// `mesosph run CASE [--out DIR] [--threads N] [--set section.key=value]...`
void register_run_command(CLI::App& app);
}  // namespace mesosph::app
