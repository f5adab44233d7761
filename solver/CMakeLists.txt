# The physics library: Eigen and OpenMP only, never VTK.
add_subdirectory(micro)

file(GLOB MESOSPH_SOLVER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/material/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.cpp)
add_library(mesosph_solver STATIC ${MESOSPH_SOLVER_SOURCES})
target_include_directories(mesosph_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mesosph_solver PUBLIC mesosph_micro Eigen3::Eigen OpenMP::OpenMP_CXX
                      PkgConfig::TOMLPP PRIVATE mesosph_warnings)
mesosph_precompile_headers(mesosph_solver)
target_compile_definitions(mesosph_solver PUBLIC MESOSPH_VERSION="${PROJECT_VERSION}"
                           MESOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The pair loops of the SPH step vectorise only when sqrt need not set errno and the compiler may
# evaluate both sides of a branch (kernel.hpp, derivative_over_r_sq); neither changes a result.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sph/simulation.cpp PROPERTIES
                            COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math"
                            SKIP_PRECOMPILE_HEADERS ON)
