// Figure 16: the final normalised run-out [L] and deposit height [H] against the aspect ratio a,
// one point per run, with Lube et al. 2005's power laws. [L] is measured at the deposit's front
// (99 % of the mass behind it), as Lube measured the deposit; the farthest particle is drawn as
// a second, paler series.
#include <algorithm>
#include <string>
#include <utility>

#include "viz/input_error.hpp"
#include "viz/paper_figures.hpp"
#include "viz/power_laws.hpp"
#include "viz/run_summary.hpp"
#include "viz/scene_file.hpp"

namespace mesosph::viz {
namespace {

constexpr std::array<unsigned char, 3> kRunColour{214, 39, 40};
constexpr std::array<unsigned char, 3> kFarthestColour{240, 160, 160};
constexpr std::array<unsigned char, 3> kLawColour{0, 0, 0};

// The law's pieces as lines over [0, a_end]: one series per piece (the gaps between pieces stay
// empty), in the legend once.
double add_law(ChartPanel& panel, const std::vector<PowerLawPiece>& pieces, double a_end) {
  double largest = 0.0;
  bool first = true;
  for (const PowerLawPiece& piece : pieces) {
    const double from = piece.a_min, to = std::min(piece.a_max, a_end);
    if (!(from < to)) continue;
    LineSeries line{
        "Lube et al. 2005 (experiments)", {}, {}, kLawColour, SeriesStyle::Solid, first};
    constexpr int kSamples = 60;
    for (int k = 0; k <= kSamples; ++k) {
      const double a = from + (to - from) * k / kSamples;
      line.x.push_back(a);
      line.y.push_back(piece.value(a));
      largest = std::max(largest, line.y.back());
    }
    panel.series.push_back(std::move(line));
    first = false;
  }
  return largest;
}

}  // namespace

FigureSummary write_aspect_ratio_figure(const FigureRequest& request) {
  const std::vector<PowerLawPiece> laws = read_power_laws(request.power_laws);
  const auto run_out_laws = pieces_of(laws, "L"), height_laws = pieces_of(laws, "H");
  if (run_out_laws.empty() || height_laws.empty())
    throw InputError(request.power_laws, "needs laws of both quantities L and H");
  LineSeries run_out{"mesosph, deposit front", {}, {}, kRunColour, SeriesStyle::Markers};
  LineSeries farthest{"mesosph, farthest particle", {}, {}, kFarthestColour, SeriesStyle::Markers};
  LineSeries height{"mesosph runs", {}, {}, kRunColour, SeriesStyle::Markers};
  for (const auto& dir : request.dirs) {
    const SceneDescription scene = read_scene_file(dir / "scene.json");
    const RunSummary summary = read_run_summary(dir / "summary.json");
    const double a = scene.column_height_m / scene.column_length_m;
    run_out.x.push_back(a);
    run_out.y.push_back(summary.deposit_front_norm);
    farthest.x.push_back(a);
    farthest.y.push_back(summary.run_out_norm);
    height.x.push_back(a);
    height.y.push_back(summary.height_norm);
  }

  // Wide enough to show both pieces of each law around the runs.
  const double a_end = std::max(4.0, 1.15 * *std::max_element(run_out.x.begin(), run_out.x.end()));
  ChartPanel left{"(a) Final normalised run-out", "a = Hi / Li (-)", "[L] = (Lf - Li) / Li (-)", {},
                  AxisRange{0.0, a_end},          std::nullopt};
  ChartPanel right{"(b) Final normalised deposit height",
                   "a = Hi / Li (-)",
                   "[H] = Hf / Li (-)",
                   {},
                   AxisRange{0.0, a_end},
                   std::nullopt};
  const double left_top = std::max(add_law(left, run_out_laws, a_end),
                                   *std::max_element(farthest.y.begin(), farthest.y.end()));
  const double right_top = std::max(add_law(right, height_laws, a_end),
                                    *std::max_element(height.y.begin(), height.y.end()));
  left.y_range = AxisRange{0.0, 1.15 * left_top};
  right.y_range = AxisRange{0.0, 1.15 * right_top};
  left.series.push_back(std::move(farthest));
  left.series.push_back(std::move(run_out));
  right.series.push_back(std::move(height));

  const ChartLayout layout{request.width > 0 ? request.width : 1600,
                           request.height > 0 ? request.height : 700, 2};
  return {request.out, write_line_charts({left, right}, request.out, layout), 2};
}

}  // namespace mesosph::viz
