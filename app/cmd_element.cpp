#include "app/cmd_element.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/command_status.hpp"
#include "app/exit_codes.hpp"
#include "app/micro_options.hpp"
#include "solver/micro/element_test.hpp"
#include "solver/scenario/atomic_write.hpp"

#ifdef MESOSPH_HAVE_VIZ
#include "viz/line_chart.hpp"
#endif

namespace mesosph::app {
namespace {

struct ElementCommand {
  std::string test = "triaxial";
  micro::ElementTestOptions options;
  std::string out_dir = "out/element";
  bool plot = false;
};

// The library names its keys as in a case file (element.p0, micro.e0); the command line user
// typed --p0, --e0: say it their way.
std::string with_option_names(std::string message) {
  const std::pair<const char*, const char*> keys[] = {
      {"element.p0", "--p0"},
      {"element.strain_step", "--step"},
      {"element.strain", "--strain"},
      {"element.orientations", "--orientations"},
      {"micro.orientations", "--orientations"},
      {"micro.e0", "--e0"},
      {"micro.water_content", "--water"},
      {"micro.grain_radius_m", "--grain-radius"},
  };
  for (const auto& [key, option] : keys) {
    const std::size_t at = message.find(key);
    if (at != std::string::npos) {
      message.replace(at, std::string(key).size(), option);
      break;
    }
  }
  return message;
}

std::string element_csv(const micro::ElementResult& result) {
  std::ostringstream csv;
  csv << std::setprecision(10);
  // Scalars compression-positive (soil mechanics); sigma_* tension-positive (the solver's sign).
  csv << "axial_strain,volumetric_strain,p_Pa,q_Pa,q_over_p,sigma_xx_Pa,sigma_yy_Pa,sigma_zz_Pa,"
         "sigma_xy_Pa,sigma_xz_Pa,sigma_yz_Pa,active_fraction,control_residual_Pa\n";
  for (const micro::ElementRecord& r : result.records) {
    csv << r.axial_strain << ',' << r.volumetric_strain << ',' << r.p << ',' << r.q << ','
        << r.q_over_p << ',' << r.stress(0, 0) << ',' << r.stress(1, 1) << ',' << r.stress(2, 2)
        << ',' << r.stress(0, 1) << ',' << r.stress(0, 2) << ',' << r.stress(1, 2) << ','
        << r.active_fraction << ',' << r.control_residual << '\n';
  }
  return csv.str();
}

std::string summary_json(const ElementCommand& c, const micro::ElementResult& r) {
  const micro::MicroParameters& m = c.options.micro;
  std::ostringstream json;
  json << std::setprecision(10);
  json << "{\n"
       << "  \"test\": \"" << c.test << "\",\n"
       << "  \"status\": \"" << (r.stopped.empty() ? "completed" : r.stopped) << "\",\n"
       << "  \"sign_convention\": \"axial_strain, volumetric_strain, p, q compression-positive; "
          "sigma_* tension-positive\",\n"
       << "  \"p0_Pa\": " << c.options.p0 << ",\n"
       << "  \"e0\": " << m.e0 << ",\n"
       << "  \"kn_over_r_Pa\": " << m.kn_over_r << ",\n"
       << "  \"kt_over_kn\": " << m.kt_over_kn << ",\n"
       << "  \"phi_g_deg\": " << m.phi_g_deg << ",\n"
       << "  \"water_content\": " << m.water_content << ",\n"
       << "  \"grain_radius_m\": " << m.grain_radius_m << ",\n"
       << "  \"closure\": \"" << micro::to_string(m.closure) << "\",\n"
       << "  \"failure_label\": \"" << micro::to_string(m.label) << "\",\n"
       << "  \"meso_volume\": \"" << micro::to_string(m.volume) << "\",\n"
       << "  \"reactivation\": \"" << micro::to_string(m.reactivation) << "\",\n"
       << "  \"final_strain\": " << c.options.final_strain << ",\n"
       << "  \"strain_step\": " << r.strain_step << ",\n"
       << "  \"orientations\": " << r.orientations << ",\n"
       << "  \"seed\": " << c.options.seed << ",\n"
       << "  \"peak_q_over_p\": " << r.peak_q_over_p << ",\n"
       << "  \"axial_strain_at_peak\": " << r.axial_strain_at_peak << ",\n"
       << "  \"phi_peak_deg\": " << r.phi_peak_deg << ",\n"
       << "  \"peak_principal_ratio\": ";
  if (c.options.kind == micro::ElementTestKind::biaxial) {
    json << r.peak_principal_ratio;
  } else {
    json << "null";
  }
  json << ",\n"
       << "  \"bulk_modulus_Pa\": " << r.bulk_modulus << ",\n"
       << "  \"final_active_fraction\": "
       << (r.records.empty() ? 0.0 : r.records.back().active_fraction) << ",\n"
       << "  \"max_control_residual_Pa\": " << r.max_control_residual << ",\n"
       << "  \"rve_updates\": " << r.rve_updates << ",\n"
       << "  \"wall_time_s\": " << r.wall_time_s << "\n"
       << "}\n";
  return json.str();
}

#ifdef MESOSPH_HAVE_VIZ
void write_plot(const micro::ElementResult& r, const std::filesystem::path& file,
                const std::string& test) {
  viz::LineSeries ratio{"q/p", {}, {}, {200, 30, 30}};
  viz::LineSeries volume{"volumetric strain (%)", {}, {}, {30, 30, 200}};
  for (const micro::ElementRecord& row : r.records) {
    ratio.x.push_back(100.0 * row.axial_strain);
    ratio.y.push_back(row.q_over_p);
    volume.x.push_back(100.0 * row.axial_strain);
    volume.y.push_back(100.0 * row.volumetric_strain);
  }
  const std::string x_label = test == "shear" ? "shear strain (%)" : "axial strain (%)";
  std::vector<viz::ChartPanel> panels;
  panels.push_back({test + ": stress ratio", x_label, "q/p", {ratio}});
  panels.push_back(
      {test + ": volumetric strain (contraction > 0)", x_label, "eps_v (%)", {volume}});
  viz::write_line_charts_png(panels, file);
}
#endif

void run(const ElementCommand& command) {
  ElementCommand c = command;
  try {
    c.options.kind = micro::parse_element_test(c.test);
    micro::validate(c.options);
#ifndef MESOSPH_HAVE_VIZ
    if (c.plot) {
      throw std::invalid_argument(
          "--plot: this build has no renderer (configured with MESOSPH_BUILD_VIZ=OFF)");
    }
#endif
  } catch (const std::invalid_argument& error) {
    std::cerr << "mesosph element: " << with_option_names(error.what()) << '\n';
    set_exit_code(kExitBadInput);
    return;
  }
  try {
    const micro::ElementResult result = micro::run_element_test(c.options);
    const std::filesystem::path dir(c.out_dir);
    std::filesystem::create_directories(dir);
    scenario::write_file_atomically(dir / "element.csv", element_csv(result));
    scenario::write_file_atomically(dir / "summary.json", summary_json(c, result));
#ifdef MESOSPH_HAVE_VIZ
    if (c.plot) write_plot(result, dir / "element.png", c.test);
#endif
    std::printf(
        "%s: %d orientations, peak q/p %.4f (phi %.2f deg) at %.3f %% strain, "
        "K = %.4g Pa, %.2f s -> %s\n",
        c.test.c_str(), result.orientations, result.peak_q_over_p, result.phi_peak_deg,
        100.0 * result.axial_strain_at_peak, result.bulk_modulus, result.wall_time_s,
        dir.string().c_str());
    if (!result.stopped.empty()) {
      std::cerr << "mesosph element: " << result.stopped
                << " (element.csv ends at the last step that held it)\n";
      set_exit_code(kExitUnstable);
      return;
    }
    set_exit_code(kExitOk);
  } catch (const std::invalid_argument& error) {
    std::cerr << "mesosph element: " << with_option_names(error.what()) << '\n';
    set_exit_code(kExitBadInput);
  } catch (const std::exception& error) {
    std::cerr << "mesosph element: " << error.what() << '\n';
    set_exit_code(kExitFailure);
  }
}

}  // namespace

void register_element_command(CLI::App& app) {
  auto command = std::make_shared<ElementCommand>();
  CLI::App* sub = app.add_subcommand(
      "element",
      "Element test of one 3D-H RVE: isotropic, drained triaxial, plane-strain (biaxial), "
      "oedometer, shear");
  sub->add_option("test", command->test, "isotropic | triaxial | biaxial | oedometer | shear")
      ->required();
  sub->add_option("--p0", command->options.p0, "confining pressure (Pa)")->capture_default_str();
  sub->add_option("--e0", command->options.micro.e0, "initial void ratio")->capture_default_str();
  sub->add_option("--orientations", command->options.orientations,
                  "approximate number of meso-structures (50 ... 10000)")
      ->capture_default_str();
  sub->add_option("--strain", command->options.final_strain,
                  "final axial strain (triaxial, oedometer) or shear strain (shear)")
      ->capture_default_str();
  sub->add_option("--step", command->options.strain_step,
                  "strain per recorded step; 0: 1e-4 p0 / 100 kPa, at most 1e-4")
      ->capture_default_str();
  sub->add_option("--water", command->options.micro.water_content,
                  "gravimetric water content (0.10 = 10 %)")
      ->capture_default_str();
  sub->add_option("--grain-radius", command->options.micro.grain_radius_m,
                  "grain radius for capillary forces (m)")
      ->capture_default_str();
  sub->add_option("--seed", command->options.seed, "seed of the psi jitter")->capture_default_str();
  add_reactivation_option(sub, &command->options.micro.reactivation);
  add_failure_label_option(sub, &command->options.micro.label);
  sub->add_option("--out", command->out_dir, "output directory")->capture_default_str();
  sub->add_flag("--plot", command->plot, "also write element.png (q/p and eps_v vs strain)");
  sub->callback([command] { run(*command); });
}

}  // namespace mesosph::app
