find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per area, mirroring solver/ and viz/.
function(mesosph_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(mesosph_${name}_tests ${sources})
  target_link_libraries(mesosph_${name}_tests PRIVATE ${ARGN} GTest::gtest_main mesosph_warnings)
  # Suites that link the same libraries compile with the same macros, which a precompiled header
  # requires: they share the first one's.
  string(MAKE_C_IDENTIFIER "mesosph_test_pch_${ARGN}" owner_key)
  get_property(owner GLOBAL PROPERTY ${owner_key})
  if(MESOSPH_PCH AND owner)
    target_precompile_headers(mesosph_${name}_tests REUSE_FROM ${owner})
  else()
    mesosph_precompile_headers(mesosph_${name}_tests <gtest/gtest.h>)
    set_property(GLOBAL PROPERTY ${owner_key} mesosph_${name}_tests)
  endif()
  target_compile_definitions(mesosph_${name}_tests PRIVATE
                             MESOSPH_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/reference"
                             MESOSPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                             MESOSPH_BINARY="$<TARGET_FILE:mesosph>")
  # ctest runs tests side by side on few cores: one OpenMP thread each, and threads that sleep
  # rather than spin while they wait (a spinning team under oversubscription is many times
  # slower). Tests of thread-count independence set their own counts.
  # The validation runs take seconds to minutes, the rest milliseconds: ctest starts the costly
  # ones first (a clean build has no timings of its own), so that the short tests fill the cores
  # at the end instead of one long run ending the suite alone.
  set(cost 1)
  if(name STREQUAL "validation")
    set(cost 100)
  endif()
  # One value per property: the discovery script splits a list value (A;B) into separate
  # arguments, and set_tests_properties then takes B for a property name.
  gtest_discover_tests(mesosph_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name}
                       ENVIRONMENT "OMP_NUM_THREADS=1"
                       ENVIRONMENT_MODIFICATION "OMP_WAIT_POLICY=set:PASSIVE" COST ${cost})
endfunction()

mesosph_test_suite(sph mesosph_solver)
mesosph_test_suite(material mesosph_solver)
mesosph_test_suite(scenario mesosph_solver)
# The bad-input table is also run through the executable.
add_dependencies(mesosph_scenario_tests mesosph)
mesosph_test_suite(micro mesosph_micro)

# solver/micro/vector_math.hpp has three paths (libmvec's AVX-512 or AVX2 variants, or libm), and
# the native build compiles one. The capillary block's tests are built again with the target
# narrowed, from the sources they need alone (an executable that linked mesosph_micro could take
# the native copy of an inline function). -march=native passes its extensions as explicit -m
# flags, which a later -march does not undo: the -mno- flags do. Each suite checks which path it
# compiled.
function(mesosph_vector_path_suite path)
  set(name mesosph_capillary_${path}_tests)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/micro/test_capillary_forces.cpp
                 ${PROJECT_SOURCE_DIR}/solver/micro/capillary.cpp
                 ${PROJECT_SOURCE_DIR}/solver/micro/parameters.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE MESOSPH_EXPECTED_VECTOR_PATH="${path}")
  target_link_libraries(${name} PRIVATE GTest::gtest_main mesosph_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${path}." PROPERTIES LABELS micro)
endfunction()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-march=native")
  check_cxx_source_compiles("#ifndef __AVX512F__\n#error\n#endif\nint main() {}"
                            MESOSPH_HOST_HAS_AVX512)
  check_cxx_source_compiles("#ifndef __AVX2__\n#error\n#endif\nint main() {}" MESOSPH_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  # The native suite runs the host's widest path; these, the others the host can execute.
  if(MESOSPH_HOST_HAS_AVX2 AND (MESOSPH_HOST_HAS_AVX512 OR NOT MESOSPH_NATIVE))
    mesosph_vector_path_suite(avx2 -march=x86-64-v3 -mno-avx512f)
  endif()
  if(MESOSPH_HOST_HAS_AVX2 AND MESOSPH_NATIVE)
    mesosph_vector_path_suite(scalar -march=x86-64 -mno-avx)
  endif()
endif()
mesosph_test_suite(validation mesosph_solver)
if(MESOSPH_BUILD_VIZ)
  mesosph_test_suite(viz mesosph_viz mesosph_solver)
  mesosph_link_renderer(mesosph_viz_tests)
  # The picture commands are also tested through the executable.
  add_dependencies(mesosph_viz_tests mesosph)
endif()
