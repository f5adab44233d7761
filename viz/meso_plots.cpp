#include "viz/meso_plots.hpp"

#include <vtkPolyData.h>

#include "viz/initial_column.hpp"
#include "viz/meso_record.hpp"
#include "viz/particle_series.hpp"
#include "viz/polar_plot.hpp"
#include "viz/probe_map.hpp"

namespace mesosph::viz {
namespace {

// One figure of a stress: a panel per particle.
PolarFigure figure_of(const MesoRecord& record, MesoStress stress, const std::string& title) {
  PolarFigure figure;
  figure.title = title;
  figure.unit = "kPa";
  figure.caption = meso_caption(stress);
  figure.columns = 3;
  for (const ProbeRecord& particle : record.probes)
    figure.panels.push_back(meso_panel(record, particle, stress, probe_title(particle.probe)));
  return figure;
}

}  // namespace

MesoPlotSummary write_meso_plots(const std::filesystem::path& dir, int width, int height) {
  // Everything is read first, so that bad input leaves no picture behind.
  const MesoRecord record = read_meso_record(dir);
  // The map shows the first particle frame; a run without particle files
  // (output.particles = false) gets its starting lattice from scene.json instead.
  const std::filesystem::path pvd = dir / "particles.pvd";
  const vtkSmartPointer<vtkPolyData> column =
      std::filesystem::exists(pvd) ? read_vtp_frame(read_pvd_file(pvd).front().file, {})
                                   : initial_column(record.scene);

  MesoPlotSummary summary;
  summary.probes = record.probes.size();
  summary.times = record.times.size();
  const std::string& name = record.scene.case_name;
  const PolarFigure normal =
      figure_of(record, MesoStress::Normal, name + ": meso-scale normal stress \u03c3n(\u03c6)");
  const PolarFigure tangential = figure_of(record, MesoStress::Tangential,
                                           name + ": meso-scale tangential stress \u03c3t(\u03c6)");
  std::vector<ProbeParticle> probes;
  for (const ProbeRecord& particle : record.probes) probes.push_back(particle.probe);

  const std::filesystem::path meso = dir / "meso";
  summary.files = {meso / "sigma_n.png", meso / "sigma_t.png", meso / "probes.png"};
  write_polar_figure_png(normal, summary.files[0], width, height);
  write_polar_figure_png(tangential, summary.files[1], width, height);
  write_probe_map_png(column, record.scene, probes, summary.files[2]);
  return summary;
}

}  // namespace mesosph::viz
