#pragma once
// Headless rendering: an OSMesa context drawing into a buffer this class owns, with a
// vtkGenericOpenGLRenderWindow on top. Debian's VTK 9.1 has no vtkOSOpenGLRenderWindow, so the
// context is created here and the window's "make current" / "is current" questions are answered
// from it.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

class vtkGenericOpenGLRenderWindow;

namespace mesosph::viz {

class OsmesaRenderContext {
 public:
  // Checks the GL binding (require_osmesa_binding) and creates a width x height RGBA context.
  // Throws std::runtime_error when the binding is wrong or OSMesa refuses the context.
  OsmesaRenderContext(int width, int height);
  ~OsmesaRenderContext();
  OsmesaRenderContext(const OsmesaRenderContext&) = delete;
  OsmesaRenderContext& operator=(const OsmesaRenderContext&) = delete;

  // Add renderers to this window, or hand it to a vtkContextView before its first Render.
  vtkGenericOpenGLRenderWindow* window() const;

  int width() const { return width_; }
  int height() const { return height_; }

  // Makes the context current, renders the window and waits until the buffer holds the image.
  void render();

  // The last rendered image: width * height RGBA pixels, rows bottom-up (OpenGL order), opaque
  // (alpha 255 everywhere, whatever the renderers' background alpha).
  std::span<const std::uint8_t> rgba() const { return buffer_; }

  // Writes the last rendered image as PNG (atomically); throws std::runtime_error naming the file.
  void write_png(const std::filesystem::path& file) const;

 private:
  struct Impl;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mesosph::viz
