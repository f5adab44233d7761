/* GLX entry points for rendering through OSMesa with Debian's X11-only VTK.
 *
 * VTK resolves OpenGL through GLEW's GLX flavour: everything beyond GL 1.1 comes from
 * glXGetProcAddressARB, and glewInit probes GLX (current display, version, client string).
 * With no X server those answers would come from glvnd's libGLX and fail, leaving VTK
 * half-initialised. These definitions, exported from the executable, answer GLEW instead:
 * function pointers come from OSMesa, and the GLX probe sees a private dummy display.
 * Calls about any other display are forwarded to the next definition (the real libGLX). */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <string.h>

typedef void (*mesosph_gl_proc)(void);

/* The display GLEW sees: a private address that no real X connection can have. */
static char mesosph_dummy_display;

static void* mesosph_glx_get_current_display(void) {
  return &mesosph_dummy_display;
}

/* ISO C has no cast between object and function pointers; dlsym's result is copied instead. */
static mesosph_gl_proc mesosph_next_definition(const char* name) {
  void* symbol = dlsym(RTLD_NEXT, name);
  mesosph_gl_proc proc = NULL;
  if (symbol != NULL) memcpy(&proc, &symbol, sizeof proc);
  return proc;
}

typedef int (*mesosph_query_version_fn)(void*, int*, int*);
typedef const char* (*mesosph_client_string_fn)(void*, int);

int glXQueryVersion(void* display, int* major, int* minor) {
  if (display == &mesosph_dummy_display) {
    if (major != NULL) *major = 1;
    if (minor != NULL) *minor = 4;
    return 1;
  }
  mesosph_gl_proc next = mesosph_next_definition("glXQueryVersion");
  if (next == NULL) return 0;
  return ((mesosph_query_version_fn)next)(display, major, minor);
}

const char* glXGetClientString(void* display, int name) {
  if (display == &mesosph_dummy_display) return "";
  mesosph_gl_proc next = mesosph_next_definition("glXGetClientString");
  if (next == NULL) return NULL;
  return ((mesosph_client_string_fn)next)(display, name);
}

mesosph_gl_proc glXGetProcAddressARB(const unsigned char* name) {
  const char* text = (const char*)name;
  if (text == NULL) return NULL;
  if (strcmp(text, "glXGetCurrentDisplay") == 0)
    return (mesosph_gl_proc)mesosph_glx_get_current_display;
  if (strcmp(text, "glXQueryVersion") == 0) return (mesosph_gl_proc)glXQueryVersion;
  if (strcmp(text, "glXGetClientString") == 0) return (mesosph_gl_proc)glXGetClientString;
  if (strcmp(text, "glXGetProcAddressARB") == 0 || strcmp(text, "glXGetProcAddress") == 0)
    return (mesosph_gl_proc)glXGetProcAddressARB;
  return (mesosph_gl_proc)OSMesaGetProcAddress(text);
}

mesosph_gl_proc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}
