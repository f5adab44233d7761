cmake_minimum_required(VERSION 3.25)
# VTK 9.1's CMake package pulls MPI::MPI_C, so C must be enabled alongside C++.
project(mesosph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MESOSPH_WERROR "Treat compiler warnings as errors" OFF)
option(MESOSPH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MESOSPH_BUILD_VIZ "Build the VTK pipeline (viz/) and the commands that render" ON)
option(MESOSPH_NATIVE "Tune for the build machine (-march=native)" ON)
option(MESOSPH_VEC_REPORT "Print GCC's vectorisation report for the meso-structure kernel" OFF)
option(MESOSPH_FUZZ "Build only the case-file fuzz target (clang, libFuzzer; scripts/fuzz.sh)" OFF)
option(MESOSPH_PCH "Precompile the third-party headers that most files include" ON)

# A build of its own (build/fuzz): the reader and toml++, none of the rest's dependencies.
if(MESOSPH_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)

add_library(mesosph_warnings INTERFACE)
target_compile_options(mesosph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${MESOSPH_WERROR}>:-Werror>)
if(MESOSPH_NATIVE)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()

# Parsing Eigen, GoogleTest, CLI11, VTK and the standard library is most of a file's compile time
# (6.5 of 9.8 s for a test file under the sanitizers): each target parses them once, into a
# precompiled header. Only third-party headers go in, so a file that forgets an include still
# fails to build with MESOSPH_PCH=OFF. Files with compile options of their own (the vectorised
# kernels) are left out: a header precompiled under other flags is not theirs to use.
set(MESOSPH_PCH_STD <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem> <fstream>
    <iostream> <memory> <sstream> <stdexcept> <string> <vector>)
# libstdc++'s char_traits.h silences three middle-end warnings that its own string code raises
# falsely when inlined; GCC 12 does not carry a header's #pragma GCC diagnostic into a precompiled
# header, so with one they fire on sound std::string code (a concatenation, a push_back of a
# literal: four places here). They are turned off as the header meant them to be.
if(MESOSPH_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(mesosph_warnings INTERFACE
                         -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
endif()
function(mesosph_precompile_headers target)
  list(PREPEND ARGN ${MESOSPH_PCH_STD} <Eigen/Dense>)
  if(MESOSPH_PCH)
    # Per language: the headers are C++, and a target may also hold C files. A header's closing
    # angle bracket would close the generator expression: it is written $<ANGLE-R>.
    list(TRANSFORM ARGN REPLACE ">$" "$<ANGLE-R>" OUTPUT_VARIABLE headers)
    list(TRANSFORM headers PREPEND "$<$<COMPILE_LANGUAGE:CXX>:")
    list(TRANSFORM headers APPEND ">")
    target_precompile_headers(${target} PRIVATE ${headers})
  endif()
endfunction()

add_subdirectory(solver)
if(MESOSPH_BUILD_VIZ)
  add_subdirectory(viz)
endif()
add_subdirectory(app)

if(MESOSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
