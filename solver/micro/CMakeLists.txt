# The 3D-H micromechanical model, usable without SPH.
file(GLOB MESOSPH_MICRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesosph_micro STATIC ${MESOSPH_MICRO_SOURCES})
target_include_directories(mesosph_micro PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mesosph_micro PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE mesosph_warnings)

# The meso-structure loop must vectorise (notes/meso-kernel-cost.md): -fno-trapping-math lets
# GCC 12 if-convert the blended elastic/plastic branches without changing any result.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/mesostructure_kernel.cpp PROPERTIES
                            COMPILE_OPTIONS "-fno-trapping-math;-funroll-loops")
if(MESOSPH_VEC_REPORT)
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/mesostructure_kernel.cpp APPEND PROPERTY
               COMPILE_OPTIONS "-fopt-info-vec-optimized;-fopt-info-vec-missed=${CMAKE_BINARY_DIR}/mesostructure_kernel.vec.txt")
endif()
