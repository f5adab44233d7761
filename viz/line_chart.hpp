#pragma once
// Figure-ready line charts (white background, black axes, DejaVu Sans, legend when a panel has
// several series) rendered offscreen through OSMesa and written as PNG.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mesosph::viz {

struct LineSeries {
  std::string label;
  std::vector<double> x, y;
  std::array<unsigned char, 3> rgb{0, 0, 0};
};

struct ChartPanel {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
};

// Stacks the panels vertically into one PNG, rendered offscreen (OSMesa); throws
// std::runtime_error naming the file on failure.
void write_line_charts_png(const std::vector<ChartPanel>& panels, const std::filesystem::path& file,
                           int width = 1200, int height = 900);

}  // namespace mesosph::viz
