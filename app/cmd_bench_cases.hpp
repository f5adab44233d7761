#pragma once
// `mesosph bench cases`: collapse cases run one after the other, their cost and deposit in one
// table (cases.csv, cases.md).

#include <CLI/CLI.hpp>

namespace mesosph::app {

void register_bench_cases(CLI::App& bench);

}  // namespace mesosph::app
