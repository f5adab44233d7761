#pragma once
#include <CLI/CLI.hpp>

namespace mesosph::app {
// `mesosph bench sph [--out DIR]`: particle-steps per second of the dam break, split by part.
void register_bench_sph(CLI::App& bench);
}  // namespace mesosph::app
