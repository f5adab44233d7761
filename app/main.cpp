// mesosph: multi-scale (SPH + 3D-H) granular column collapse, headless.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cmd_bench_accuracy.hpp"
#include "app/cmd_bench_cases.hpp"
#include "app/cmd_bench_sph.hpp"
#include "app/cmd_bench_stability.hpp"
#ifdef MESOSPH_HAVE_VIZ
#include "app/cmd_bench_render.hpp"
#include "app/cmd_figure.hpp"
#include "app/cmd_meso.hpp"
#include "app/cmd_render.hpp"
#endif
#include "app/cmd_run.hpp"
#include "app/command_status.hpp"
#include "app/exit_codes.hpp"

namespace mesosph::app {
void register_element_command(CLI::App& app);
void register_bench_micro(CLI::App& bench);
}  // namespace mesosph::app

int main(int argc, char** argv) {
  using namespace mesosph::app;
  CLI::App app{"mesosph " MESOSPH_VERSION
               ": granular column collapse with SPH and the 3D-H micromechanical model"};
  app.set_version_flag("--version", "mesosph " MESOSPH_VERSION);
  app.require_subcommand(1);
  register_run_command(app);
  register_element_command(app);
#ifdef MESOSPH_HAVE_VIZ
  register_render_command(app);
  register_meso_command(app);
  register_figure_command(app);
#endif
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: throughput of the solver's parts");
  bench->require_subcommand(1);
  register_bench_sph(*bench);
  register_bench_micro(*bench);
  register_bench_stability(*bench);
  register_bench_accuracy(*bench);
  register_bench_cases(*bench);
#ifdef MESOSPH_HAVE_VIZ
  register_bench_render(*bench);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return command_exit_code();
}
