#include "viz/gl_binding.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

extern "C" {
// Defined in gl_shim.c; its address tells which object holds the shim.
void (*glXGetProcAddressARB(const unsigned char* name))(void);
}

namespace mesosph::viz {
namespace {

std::string library_of_address(const void* address) {
  Dl_info info{};
  if (address == nullptr || dladdr(address, &info) == 0 || info.dli_fname == nullptr) return {};
  return info.dli_fname;
}

// The executable appears in dladdr as argv[0] or an empty name; /proc/self/exe makes it readable.
std::string readable_name(const std::string& library) {
  if (!library.empty()) return library;
  std::error_code error;
  auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("the executable") : executable.string();
}

}  // namespace

std::string library_defining(void* handle, const char* symbol) {
  dlerror();
  void* address = dlsym(handle, symbol);
  if (address == nullptr) return {};
  return readable_name(library_of_address(address));
}

GlBinding current_gl_binding() {
  void* shim_address = nullptr;
  auto shim_function = &glXGetProcAddressARB;
  static_assert(sizeof shim_address == sizeof shim_function);
  std::memcpy(&shim_address, &shim_function, sizeof shim_address);
  return GlBinding{library_defining(RTLD_DEFAULT, "glGetString"),
                   library_defining(RTLD_DEFAULT, "glXGetProcAddressARB"),
                   readable_name(library_of_address(shim_address))};
}

void require_osmesa_binding(const GlBinding& binding) {
  const auto gl_file = std::filesystem::path(binding.gl_library).filename().string();
  const bool gl_ok = gl_file.starts_with("libOSMesa");
  const bool proc_ok =
      !binding.proc_address_library.empty() && binding.proc_address_library == binding.shim_library;
  if (gl_ok && proc_ok) return;
  std::string message = "OpenGL symbols are bound to the wrong libraries, refusing to render:";
  if (!gl_ok)
    message += " glGetString resolved into '" +
               (binding.gl_library.empty() ? std::string("nothing") : binding.gl_library) +
               "', expected libOSMesa;";
  if (!proc_ok)
    message += " glXGetProcAddressARB resolved into '" +
               (binding.proc_address_library.empty() ? std::string("nothing")
                                                     : binding.proc_address_library) +
               "', expected the mesosph GLX shim in '" + binding.shim_library + "';";
  message +=
      " link the executable with mesosph_link_renderer() (libOSMesa before glvnd's libOpenGL/libGL,"
      " shim exported) and do not preload or link OpenGL::GL/GLX";
  throw std::runtime_error(message);
}

}  // namespace mesosph::viz
