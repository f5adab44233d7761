#pragma once
// Which shared objects the OpenGL entry points bound to in this process. With Debian's X11-only
// VTK, a wrong link order is silent (all-black images), so renderers check this before drawing.
#include <string>

namespace mesosph::viz {

struct GlBinding {
  std::string gl_library;            // object that glGetString resolved into
  std::string proc_address_library;  // object that glXGetProcAddressARB resolved into
  std::string shim_library;          // object that holds the project's GLX shim (gl_shim.c)
};

// Resolves the symbols the way the dynamic loader does for VTK (global scope, load order).
GlBinding current_gl_binding();

// Resolves `symbol` through `handle` (RTLD_DEFAULT or a dlopen handle) and names the object that
// defines it; empty when the symbol is not found.
std::string library_defining(void* handle, const char* symbol);

// Throws std::runtime_error naming the library each symbol bound to and what was expected:
// glGetString must come from libOSMesa and glXGetProcAddressARB from the shim.
void require_osmesa_binding(const GlBinding& binding);

}  // namespace mesosph::viz
