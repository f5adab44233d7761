// Figure 17: the normalised spreading length [L] against the normalised time [t] of each run, at
// the deposit's front (solid: 99 % of the mass behind it) and at the farthest particle (dashed),
// with the boundaries of the collapse's four phases (paper Sec. 3.3) dotted at [t] = 1, 2, 3.
#include <algorithm>
#include <utility>

#include "viz/csv_table.hpp"
#include "viz/input_error.hpp"
#include "viz/paper_figures.hpp"
#include "viz/polar_plot.hpp"
#include "viz/scene_file.hpp"

namespace mesosph::viz {

FigureSummary write_spreading_figure(const FigureRequest& request) {
  std::vector<std::string> cases;
  std::vector<LineSeries> runs, farthest;
  double t_max = 3.5, l_max = 0.0;
  for (const auto& dir : request.dirs) {
    cases.push_back(read_scene_file(dir / "scene.json").case_name);
    const CsvTable series = CsvTable::read(dir / "series.csv");
    const std::size_t t = series.column("t_norm"), l = series.column("L_norm");
    const std::size_t bulk = series.column("L_bulk_norm");
    LineSeries line, ahead;
    for (std::size_t row = 0; row < series.rows(); ++row) {
      line.x.push_back(series.number(row, t));
      line.y.push_back(series.number(row, bulk));
      ahead.x.push_back(line.x.back());
      ahead.y.push_back(series.number(row, l));
      t_max = std::max(t_max, line.x.back());
      l_max = std::max(l_max, ahead.y.back());
    }
    if (line.x.empty()) throw InputError(series.file(), "has no rows");
    runs.push_back(std::move(line));
    farthest.push_back(std::move(ahead));
  }
  const std::vector<std::string> labels = run_labels(cases, request.dirs);

  ChartPanel panel;
  panel.title = "Deposit front (solid), farthest particle (dashed); dotted: [t] = 1, 2, 3";
  panel.x_label = "[t] = t / \u221a(Hi / g) (-)";
  panel.y_label = "[L] = (L - Li) / Li (-)";
  const double top = l_max > 0.0 ? 1.1 * l_max : 1.0;
  panel.x_range = AxisRange{0.0, t_max};
  panel.y_range = AxisRange{0.0, top};
  panel.legend = LegendCorner::TopLeft;  // the curves rise to the right
  for (const double phase : {1.0, 2.0, 3.0})
    panel.series.push_back(
        {"", {phase, phase}, {0.0, top}, {70, 70, 70}, SeriesStyle::Dotted, false});
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].label = labels[i];
    runs[i].rgb = curve_colour(i, runs.size());
    farthest[i].rgb = runs[i].rgb;
    farthest[i].style = SeriesStyle::Dashed;
    farthest[i].in_legend = false;
    panel.series.push_back(std::move(runs[i]));
    panel.series.push_back(std::move(farthest[i]));
  }

  const ChartLayout layout{request.width > 0 ? request.width : 1200,
                           request.height > 0 ? request.height : 800, 1};
  return {request.out, write_line_charts({panel}, request.out, layout), 1};
}

}  // namespace mesosph::viz
