#include "viz/osmesa_render_context.hpp"

#include <GL/osmesa.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <stdexcept>
#include <string>

#include "viz/gl_binding.hpp"
#include "viz/png_file.hpp"

namespace mesosph::viz {

namespace {

// What the window's observers need: the context and the buffer it draws into.
struct OsmesaTarget {
  OSMesaContext context = nullptr;
  std::uint8_t* buffer = nullptr;
  int width = 0;
  int height = 0;

  bool make_current() const {
    return OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
  }
  bool is_current() const { return OSMesaGetCurrentContext() == context; }
};

const OsmesaTarget& target_of(void* client_data) {
  return *static_cast<const OsmesaTarget*>(client_data);
}

// Observers must not throw through VTK; a failed MakeCurrent shows as "not current" instead.
void on_make_current(vtkObject*, unsigned long, void* client_data, void*) {
  target_of(client_data).make_current();
}
void on_is_current(vtkObject*, unsigned long, void* client_data, void* call_data) {
  *static_cast<bool*>(call_data) = target_of(client_data).is_current();
}
void on_supports_opengl(vtkObject*, unsigned long, void*, void* call_data) {
  *static_cast<int*>(call_data) = 1;
}
void on_is_direct(vtkObject*, unsigned long, void*, void* call_data) {
  *static_cast<int*>(call_data) = 1;
}

}  // namespace

struct OsmesaRenderContext::Impl {
  OsmesaTarget target;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current;
  vtkNew<vtkCallbackCommand> is_current;
  vtkNew<vtkCallbackCommand> supports_opengl;
  vtkNew<vtkCallbackCommand> is_direct;
};

OsmesaRenderContext::OsmesaRenderContext(int width, int height)
    : width_(width), height_(height), impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("render context size must be positive, got " + std::to_string(width) +
                             "x" + std::to_string(height));
  require_osmesa_binding(current_gl_binding());

  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  auto& target = impl_->target;
  target.buffer = buffer_.data();
  target.width = width;
  target.height = height;
  // 24-bit depth and 8-bit stencil, as VTK's own windows request.
  target.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (target.context == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  if (!target.make_current()) {
    OSMesaDestroyContext(target.context);
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  }
  // OSMesa's buffer holds the bottom row first, as OpenGL and VTK images do.
  OSMesaPixelStore(OSMESA_Y_UP, 1);

  auto& window = impl_->window;
  window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window->SetSize(width, height);
  window->SetOwnContext(false);
  window->SetReadyForRendering(true);
  window->SetIsCurrent(true);
  window->SetMapped(1);
  // VTK's default of 8 samples makes llvmpipe about 5x slower for little visible gain.
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(0);
  const auto observe = [&](vtkCallbackCommand* command, unsigned long event,
                           void (*callback)(vtkObject*, unsigned long, void*, void*)) {
    command->SetCallback(callback);
    command->SetClientData(&impl_->target);
    window->AddObserver(event, command);
  };
  observe(impl_->make_current, vtkCommand::WindowMakeCurrentEvent, on_make_current);
  observe(impl_->is_current, vtkCommand::WindowIsCurrentEvent, on_is_current);
  observe(impl_->supports_opengl, vtkCommand::WindowSupportsOpenGLEvent, on_supports_opengl);
  observe(impl_->is_direct, vtkCommand::WindowIsDirectEvent, on_is_direct);
}

OsmesaRenderContext::~OsmesaRenderContext() {
  // VTK releases its GL resources while the context is still alive and current.
  impl_->target.make_current();
  impl_->window->Finalize();
  impl_->window = nullptr;
  OSMesaDestroyContext(impl_->target.context);
}

vtkGenericOpenGLRenderWindow* OsmesaRenderContext::window() const {
  return impl_->window;
}

void OsmesaRenderContext::render() {
  if (!impl_->target.make_current()) throw std::runtime_error("OSMesaMakeCurrent failed");
  impl_->window->Render();
  glFinish();
  // VTK clears to a transparent background (alpha 0); frames and figures are meant opaque.
  for (std::size_t alpha = 3; alpha < buffer_.size(); alpha += 4) buffer_[alpha] = 255;
}

void OsmesaRenderContext::write_png(const std::filesystem::path& file) const {
  write_rgba_png(file, width_, height_, buffer_);
}

}  // namespace mesosph::viz
