#pragma once
// PNG output of RGBA pixel buffers, written atomically.
#include <cstdint>
#include <filesystem>
#include <span>

namespace mesosph::viz {

// Writes a width x height RGBA image whose rows run bottom-up (OpenGL order) as PNG at a low
// compression level (speed matters more than a few percent of size for frames). Throws
// std::runtime_error naming the file on failure.
void write_rgba_png(const std::filesystem::path& file, int width, int height,
                    std::span<const std::uint8_t> rgba_bottom_up);

}  // namespace mesosph::viz
