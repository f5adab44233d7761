#pragma once
// `mesosph bench micro`: cost of one meso-structure update, out of cache, 1 and 2 threads.

#include <CLI/CLI.hpp>

namespace mesosph::app {

void register_bench_micro(CLI::App& bench);

}  // namespace mesosph::app
