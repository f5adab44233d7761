# The 3D-H micromechanical model, usable without SPH.
file(GLOB MESOSPH_MICRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesosph_micro STATIC ${MESOSPH_MICRO_SOURCES})
target_include_directories(mesosph_micro PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mesosph_micro PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE mesosph_warnings)
mesosph_precompile_headers(mesosph_micro)

# The meso-structure loop must vectorise (notes/meso-kernel-cost.md): -fno-trapping-math lets
# GCC 12 if-convert the blended elastic/plastic branches without changing any result.
# -fschedule-insns -fsched-pressure: the scheduler before register allocation (off by default on
# x86) interleaves the independent chains of hexagons A and B in the long loop body, which runs
# latency-bound otherwise; 15-20 % faster on Zen 5, same results bit for bit.
# -fira-region=one: registers are allocated over the whole function as one region rather than
# per loop. The loop body needs more than the 32 zmm registers, and its spill code comes out
# slightly different: about 2 % faster out of cache on Zen 5 (median of 38 interleaved pairs in
# both orders, 33 of them faster), no measurable change in cache. Register allocation only: same
# results bit for bit.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/mesostructure_kernel.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;-funroll-loops;-fschedule-insns;-fsched-pressure;-fira-region=one"
  SKIP_PRECOMPILE_HEADERS ON)
# The capillary bridges' labels (RveModel::add_capillary_virial) are selects on a comparison
# per meso-structure; under GCC's default trapping semantics they are not if-converted without
# AVX-512's masks, and the loop stays scalar on AVX2. Same results bit for bit.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/rve.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math"
  SKIP_PRECOMPILE_HEADERS ON)
# The capillary bridges' block: without errno, the square roots of its first loop are one vector
# instruction instead of a call each, and the loop vectorises. Same results bit for bit.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/capillary.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno"
  SKIP_PRECOMPILE_HEADERS ON)
if(MESOSPH_VEC_REPORT)
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/mesostructure_kernel.cpp APPEND PROPERTY
               COMPILE_OPTIONS "-fopt-info-vec-optimized")
  # Expected: "loop vectorized using 64 byte vectors" at the two 8-lane loops of advance_all
  # (lines of `for (int m = 0; m < meso_block; ++m)`); for the reasons of a failure,
  # rebuild the file by hand with -fopt-info-vec-missed.
endif()

# Vectorisation is checked, not assumed: `cmake --build <dir> --target mesosph_micro_vec_check`
# counts the AVX-512 instructions in the kernel object (about 5600 when the orientation loops
# vectorise with -march=native on an AVX-512 machine, a handful when they silently stay scalar).
find_program(MESOSPH_OBJDUMP objdump)
if(MESOSPH_OBJDUMP)
  add_custom_target(mesosph_micro_vec_check
    COMMAND sh -c "n=$(${MESOSPH_OBJDUMP} -d \"$1\" | grep -c '%zmm'); echo \"mesostructure_kernel: $n zmm instructions\"; test \"$n\" -gt 1000"
            sh "$<FILTER:$<TARGET_OBJECTS:mesosph_micro>,INCLUDE,mesostructure_kernel>"
    DEPENDS mesosph_micro
    VERBATIM)
endif()
