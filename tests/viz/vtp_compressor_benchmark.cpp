// Measures .vtp write time and size per compressor on a particle frame of realistic shape
// (20k particles, 10 arrays). Disabled by default; run it with
//   mesosph_viz_tests --gtest_also_run_disabled_tests --gtest_filter='*VtpCompressor*'
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "viz/vtp_file.hpp"

namespace mesosph::viz {
namespace {

// A settled column 0.2 m x 0.1 m x 0.05 m on a 2 mm lattice with jitter, smooth fields plus noise.
PointCloud collapse_like_frame(int particles) {
  std::mt19937 random(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  PointCloud cloud;
  const auto field = [&](const char* name, int components, ArrayType type) {
    cloud.arrays.push_back({name, components, type, {}});
    cloud.arrays.back().values.reserve(static_cast<std::size_t>(particles * components));
    return cloud.arrays.size() - 1;
  };
  const auto velocity = field("velocity", 3, ArrayType::Float32);
  const auto stress = field("stress", 9, ArrayType::Float32);
  const auto strain = field("strain", 9, ArrayType::Float32);
  const auto displacement = field("displacement", 3, ArrayType::Float32);
  const auto pressure = field("pressure", 1, ArrayType::Float32);
  const auto density = field("density", 1, ArrayType::Float32);
  const auto active = field("active_fraction", 1, ArrayType::Float32);
  const auto speed = field("speed", 1, ArrayType::Float32);
  const auto id = field("id", 1, ArrayType::Int64);
  const auto phase = field("phase", 1, ArrayType::Int32);
  for (int i = 0; i < particles; ++i) {
    const double x = 0.002 * (i % 100) + 2e-5 * noise(random);
    const double y = 0.002 * ((i / 100) % 25) + 2e-5 * noise(random);
    const double z = 0.002 * (i / 2500) + 2e-5 * noise(random);
    cloud.xyz.insert(cloud.xyz.end(), {x, y, z});
    const double depth = 0.2 - z;
    const double v[3] = {0.8 * x * z + 1e-3 * noise(random), 1e-4 * noise(random),
                         -0.5 * z * x + 1e-3 * noise(random)};
    for (const double c : v) cloud.arrays[velocity].values.push_back(c);
    for (int c = 0; c < 9; ++c)
      cloud.arrays[stress].values.push_back((c % 4 == 0 ? -1.6e4 * depth : 0.0) +
                                            50.0 * noise(random));
    for (int c = 0; c < 9; ++c) cloud.arrays[strain].values.push_back(1e-3 * noise(random));
    for (const double c : v) cloud.arrays[displacement].values.push_back(0.01 * c);
    cloud.arrays[pressure].values.push_back(1.6e4 * depth + 30.0 * noise(random));
    cloud.arrays[density].values.push_back(1600.0 + noise(random));
    cloud.arrays[active].values.push_back(std::clamp(0.8 + 0.05 * noise(random), 0.0, 1.0));
    cloud.arrays[speed].values.push_back(std::hypot(v[0], v[1], v[2]));
    cloud.arrays[id].values.push_back(i);
    cloud.arrays[phase].values.push_back(i % 7 == 0 ? 1 : 0);
  }
  return cloud;
}

TEST(VtpCompressorBenchmark, DISABLED_WriteTimeAndSize) {
  for (const int particles : {20'000, 200'000}) {
    const PointCloud cloud = collapse_like_frame(particles);
    const auto dir = std::filesystem::temp_directory_path() /
                     ("mesosph_vtp_benchmark_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const struct {
      VtpCompressor compressor;
      const char* name;
    } choices[] = {
        {VtpCompressor::None, "none"}, {VtpCompressor::Lz4, "lz4"}, {VtpCompressor::Zlib, "zlib"}};
    for (const auto& choice : choices) {
      const auto file = dir / (std::string(choice.name) + ".vtp");
      double best_ms = 1e30;
      for (int repeat = 0; repeat < 7; ++repeat) {
        const auto start = std::chrono::steady_clock::now();
        write_vtp_file(file, cloud, choice.compressor);
        const std::chrono::duration<double, std::milli> elapsed =
            std::chrono::steady_clock::now() - start;
        best_ms = std::min(best_ms, elapsed.count());
      }
      std::printf("%7d particles  %-5s %8.1f ms %10.0f kB\n", particles, choice.name, best_ms,
                  static_cast<double>(std::filesystem::file_size(file)) / 1024.0);
    }
    std::filesystem::remove_all(dir);
  }
}

}  // namespace
}  // namespace mesosph::viz
