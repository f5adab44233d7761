#pragma once
// `mesosph meso DIR`: the meso-scale stresses of the tracked particles (paper Figs. 19-20) as
// polar plots, DIR/meso/sigma_n.png and DIR/meso/sigma_t.png (a panel per particle, a closed curve
// per probe time), and DIR/meso/probes.png, the map of where the particles start (Fig. 14a).
#include <filesystem>
#include <vector>

namespace mesosph::viz {

struct MesoPlotSummary {
  std::vector<std::filesystem::path> files;
  std::size_t probes = 0, times = 0;
};

// Reads DIR/scene.json, DIR/particles.pvd (its first frame; without the file, the map's column is
// the starting lattice of scene.json), DIR/meso/probes.csv and each particle's
// DIR/meso/<label>.csv before writing anything. Throws InputError naming the file (and
// column) for missing or malformed input, std::runtime_error when a picture cannot be written.
MesoPlotSummary write_meso_plots(const std::filesystem::path& dir, int width = 1500,
                                 int height = 1100);

}  // namespace mesosph::viz
