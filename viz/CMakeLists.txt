# VTK pipeline: .vtp/.pvd writer, OSMesa render context, charts. Never changes solver state.
#
# Debian's VTK 9.1 is built for X11 only, so rendering goes through OSMesa with a small GLX shim
# (gl_shim.c). Which library each GL symbol binds to is decided by the executable's load order,
# and a mistake is silent (black images): every executable that renders calls
# mesosph_link_renderer(<target>) (see /work/shared/notes/headless-rendering.md).
find_package(VTK REQUIRED COMPONENTS
             CommonCore CommonDataModel IOXML IOXMLParser IOImage
             RenderingCore RenderingOpenGL2 RenderingFreeType RenderingContext2D
             RenderingContextOpenGL2 RenderingAnnotation ChartsCore ViewsContext2D
             IOExportGL2PS RenderingGL2PSOpenGL2)
find_library(MESOSPH_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(MESOSPH_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_file(MESOSPH_DEJAVU_SANS_FILE DejaVuSans.ttf
          PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/TTF /usr/share/fonts/dejavu
          NO_DEFAULT_PATH REQUIRED)

file(GLOB MESOSPH_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(mesosph_viz STATIC ${MESOSPH_VIZ_SOURCES})
target_include_directories(mesosph_viz PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(mesosph_viz SYSTEM PUBLIC ${MESOSPH_OSMESA_INCLUDE_DIR})
# VTK's headers are SYSTEM includes through its imported targets; their warnings do not count.
target_link_libraries(mesosph_viz PUBLIC mesosph_solver ${VTK_LIBRARIES} ${MESOSPH_OSMESA_LIBRARY}
                      ${CMAKE_DL_LIBS} PRIVATE mesosph_warnings)
mesosph_precompile_headers(mesosph_viz <vtkNew.h> <vtkPolyData.h> <vtkSmartPointer.h>)
target_compile_definitions(mesosph_viz PRIVATE
                           MESOSPH_DEJAVU_SANS_FILE="${MESOSPH_DEJAVU_SANS_FILE}")
# Registers VTK's object factories (OpenGL renderers, FreeType text, 2D context device).
vtk_module_autoinit(TARGETS mesosph_viz MODULES ${VTK_LIBRARIES})

# Gives an executable that renders the load order OSMesa needs: libOSMesa as its first direct
# dependency (ahead of glvnd's libOpenGL/libGL, which VTK and GLEW pull in), the shim pulled out of
# the static library and exported. The link options precede all objects and libraries on the link
# line, which is what puts libOSMesa first. Never link OpenGL::GL or OpenGL::GLX into such a target.
function(mesosph_link_renderer target)
  target_link_libraries(${target} PRIVATE mesosph_viz)
  set(options "LINKER:--no-as-needed" "${MESOSPH_OSMESA_LIBRARY}"
      "LINKER:-u,glXGetProcAddressARB")
  # The GLX shim's names, exported from the executable so GLEW (inside VTK) finds them first.
  foreach(symbol glXGetProcAddressARB glXGetProcAddress glXQueryVersion glXGetClientString)
    list(APPEND options "LINKER:--export-dynamic-symbol=${symbol}")
  endforeach()
  target_link_options(${target} PRIVATE ${options})
endfunction()
