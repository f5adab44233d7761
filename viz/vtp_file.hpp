#pragma once
// One particle cloud as a VTK XML PolyData (.vtp) file: positions as Float64 points, one vertex
// cell per particle (so ParaView draws them), and every PointArray as point data of its own type.
#include <filesystem>

#include "viz/particle_writer.hpp"

namespace mesosph::viz {

enum class VtpCompressor { None, Lz4, Zlib };

// The compressor the series writer uses, chosen by measurement (vtp_compressor_benchmark.cpp,
// 20k particles x 10 arrays, inline binary, 2 cores): none 21 ms / 4.07 MB, LZ4 21 ms / 3.88 MB,
// zlib 88 ms / 3.33 MB. LZ4 costs nothing over raw (less data to base64-encode) and shrinks
// constant or integer fields a lot; zlib is 4x slower for 14 % less on noisy float data.
inline constexpr VtpCompressor default_vtp_compressor = VtpCompressor::Lz4;

// Checks the cloud's shape and throws std::runtime_error naming `file` and the offending array
// (sizes that do not match the point count, bad component counts, empty or repeated names,
// integer arrays with values that are not whole numbers in range). NaN in float data is kept:
// an unstable run should still be inspectable.
void validate_point_cloud(const PointCloud& cloud, const std::filesystem::path& file);

// Writes `cloud` to `file` as inline binary (never appended: ParaView 5.11 with Debian 12's
// patched libexpat cannot read appended data), atomically. Throws std::runtime_error naming the
// file on failure.
void write_vtp_file(const std::filesystem::path& file, const PointCloud& cloud,
                    VtpCompressor compressor = default_vtp_compressor);

}  // namespace mesosph::viz
