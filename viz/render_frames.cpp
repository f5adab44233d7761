#include "viz/render_frames.hpp"

#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "solver/scenario/atomic_write.hpp"
#include "viz/frame_renderer.hpp"
#include "viz/input_error.hpp"
#include "viz/particle_series.hpp"
#include "viz/scene_file.hpp"
#include "viz/series_extent.hpp"
#include "viz/video_encoder.hpp"

namespace mesosph::viz {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The frames to draw: all, or those nearest the requested times (each once, in series order).
std::vector<std::size_t> selected_frames(const std::vector<SeriesFrame>& frames,
                                         const std::vector<double>& times) {
  std::vector<std::size_t> indices;
  if (times.empty()) {
    for (std::size_t i = 0; i < frames.size(); ++i) indices.push_back(i);
    return indices;
  }
  std::set<std::size_t> chosen;
  for (const double t : times) chosen.insert(nearest_frame(frames, t));
  return {chosen.begin(), chosen.end()};
}

}  // namespace

std::filesystem::path frame_file(const std::filesystem::path& dir, std::size_t index) {
  std::string number = std::to_string(index);
  if (number.size() < 4) number.insert(0, 4 - number.size(), '0');
  return dir / "frames" / ("frame_" + number + ".png");
}

FrameSummary render_frames(const FrameOptions& options) {
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw std::invalid_argument("picture size must be 16 ... 8192 pixels a side, got " +
                                std::to_string(options.width) + "x" +
                                std::to_string(options.height));
  const VideoFormat format{options.width, options.height, options.fps};
  if (options.video) validate_video_format(format);
  if (!options.png && !options.video)
    throw std::invalid_argument("nothing to write: neither pictures nor a video were asked for");
  if (!std::filesystem::is_directory(options.dir))
    throw InputError(options.dir, "no such output directory");

  const auto start = Clock::now();
  const SceneDescription scene = read_scene_file(options.dir / "scene.json");
  const std::vector<SeriesFrame> frames = read_pvd_file(options.dir / "particles.pvd");
  const bool arrows = options.arrows.value_or(options.field == FrameField::Velocity);
  const SeriesExtent extent = survey_frames(frames, options.field, arrows);

  FrameSummary summary;
  summary.series_frames = frames.size();
  summary.rendered = selected_frames(frames, options.times);
  const FrameStyle style = shared_frame_style(extent, options.field, arrows, options.width,
                                              options.height, scene.spacing_m);
  summary.range = style.range;
  summary.world = style.world;
  summary.seconds_reading = seconds_since(start);

  if (options.png) {
    std::error_code error;
    std::filesystem::create_directories(options.dir / "frames", error);
    if (error)
      throw std::runtime_error("cannot create " + (options.dir / "frames").string() + ": " +
                               error.message());
    scenario::remove_abandoned_temporaries(options.dir / "frames");  // a killed render's
  }
  FrameRenderer renderer(style, scene);
  const auto draw = [&](std::size_t index) {
    auto t0 = Clock::now();
    const SeriesFrame& frame = frames[index];
    const auto data = read_vtp_frame(frame.file, frame_arrays(options.field, arrows));
    const auto values = field_values(data, options.field, frame.file);
    summary.seconds_reading += seconds_since(t0);
    t0 = Clock::now();
    renderer.render(data, values, frame.time);
    summary.seconds_rendering += seconds_since(t0);
    if (options.png) {
      t0 = Clock::now();
      const auto file = frame_file(options.dir, index);
      renderer.write_png(file);
      summary.files.push_back(file);
      summary.seconds_writing += seconds_since(t0);
    }
  };

  if (options.video) {
    summary.video = options.dir / "collapse.mp4";
    encode_video(summary.video, format, [&](VideoEncoder& encoder) {
      for (const std::size_t index : summary.rendered) {
        draw(index);
        const auto t0 = Clock::now();
        encoder.add_frame(renderer.rgba());
        summary.seconds_writing += seconds_since(t0);
      }
    });
  } else {
    for (const std::size_t index : summary.rendered) draw(index);
  }
  return summary;
}

}  // namespace mesosph::viz
