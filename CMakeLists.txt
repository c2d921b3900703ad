cmake_minimum_required(VERSION 3.25)
project(dmls-study VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "DEM + heat-conduction simulation of DMLS powder beds and parameter campaigns")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DMLS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DMLS_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(DMLS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DMLS_SANITIZE_ALL "With DMLS_SANITIZE: the reports too" OFF)
option(DMLS_NATIVE "Optimise for this machine's processor (-march=native)" ON)
option(DMLS_FUZZ "Build the libFuzzer target of the input loader (tests/fuzz/; clang only)" OFF)

# Warnings are errors for our own targets only (dependencies' headers are SYSTEM includes).
add_library(dmls_warnings INTERFACE)
target_compile_options(dmls_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
# Our numerics never read errno or the floating-point exception flags, so sqrt can be a single
# instruction and a division or square root may be evaluated where its result is then not
# selected (which lets the contact loops run in vector registers; results are unchanged).
target_compile_options(dmls_warnings INTERFACE -fno-math-errno -fno-trapping-math)
# The engine's kernels are built for this processor; the rest need no tuning.
add_library(dmls_native INTERFACE)
if(DMLS_NATIVE)
  target_compile_options(dmls_native INTERFACE -march=native)
endif()
if(DMLS_SANITIZE)
  # At -O1 whatever the build type: -O0 makes the sanitized tests ten times slower, -O3 doubles
  # the sanitized compile. GCC 12 then reports maybe-uninitialized falsely inside std::regex and
  # std::function, so that warning is off in sanitized builds only.
  # A target whose DMLS_UNSANITIZED property is on (the reports, which CI's sanitized tests, the
  # engine's and the loader's and store's, do not test; unless DMLS_SANITIZE_ALL) is compiled at
  # -O1 without the sanitizers, which halves its compile; the executables link the runtimes.
  # A target whose DMLS_SANITIZED_AT_O0 property is on (the study layer, the optimizer and the
  # designs, unless DMLS_SANITIZE_ALL: CI's sanitized tests run only their input, store and
  # bookkeeping code, never a fit or a long loop) is compiled at -O0, a third quicker than -O1.
  set(dmls_instrumented "$<NOT:$<BOOL:$<TARGET_PROPERTY:DMLS_UNSANITIZED>>>")
  set(dmls_at_o0 "$<BOOL:$<TARGET_PROPERTY:DMLS_SANITIZED_AT_O0>>")
  target_compile_options(dmls_warnings INTERFACE
                         $<${dmls_instrumented}:-fsanitize=address,undefined>
                         $<${dmls_instrumented}:-fno-sanitize-recover=undefined>
                         -fno-omit-frame-pointer $<IF:${dmls_at_o0},-O0,-O1> -g1
                         -Wno-maybe-uninitialized)
  target_link_options(dmls_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(DMLS_FUZZ)
  # Everything is built with the fuzzer's coverage and the sanitizers, so that libFuzzer sees into
  # the loader and toml++ and ASan/UBSan see all of it; scripts/fuzz.sh configures this build.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DMLS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(DMLS_SANITIZE)
    message(FATAL_ERROR "DMLS_FUZZ sanitizes already; leave DMLS_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
  # The warnings are g++'s contract (CI); clang's own (GCC pragmas it ignores) do not stop this
  # build.
  target_compile_options(dmls_warnings INTERFACE -Wno-error)
  # toml++ header-only, so that its parser is instrumented too (Debian's libtomlplusplus is not);
  # tomlplusplusConfig.cmake keeps a target that exists.
  find_path(DMLS_TOML_INCLUDE_DIR toml++/toml.h REQUIRED)
  add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
  target_include_directories(tomlplusplus::tomlplusplus INTERFACE ${DMLS_TOML_INCLUDE_DIR})
  target_compile_definitions(tomlplusplus::tomlplusplus INTERFACE TOML_HEADER_ONLY=1)
  # Its assertions do nothing, as in our NDEBUG builds (tests/fuzz/toml_assert.hpp).
  target_compile_options(tomlplusplus::tomlplusplus
                         INTERFACE -include ${PROJECT_SOURCE_DIR}/tests/fuzz/toml_assert.hpp)
endif()

# A library's public headers: its folder, seen under the folder's name from a directory of the
# build tree that holds only a link to it (build/include/dmls_engine/engine -> engine/), so that a
# target sees the headers of the libraries it links and no others ("engine/vec3.hpp" through
# dmls_engine; "reports/..." only through dmls_reports). scripts/check-layering.sh checks the
# directions between the folders (docs/architecture.md).
function(dmls_public_headers target folder)
  get_filename_component(name "${folder}" NAME)
  set(root "${PROJECT_BINARY_DIR}/include/${target}")
  file(MAKE_DIRECTORY "${root}")
  file(CREATE_LINK "${folder}" "${root}/${name}" SYMBOLIC)
  target_include_directories(${target} PUBLIC "${root}")
endfunction()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
find_package(GSL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
pkg_check_modules(UDUNITS REQUIRED IMPORTED_TARGET udunits)
# MPI is optional: with it, `mpirun -np N dmls-study campaign.toml` spreads a campaign over ranks
# (docs/scaling.md); without it everything else builds and runs the same.
find_package(MPI COMPONENTS C)
include(CMakeDependentOption)
cmake_dependent_option(DMLS_MPI "Run campaigns over MPI ranks (needs MPI's C bindings)" ON
                       "MPI_C_FOUND" OFF)

add_subdirectory(engine)
add_subdirectory(optimizer)
add_subdirectory(csv)
add_subdirectory(reports)
add_subdirectory(study)
if(DMLS_SANITIZE AND NOT DMLS_SANITIZE_ALL)
  # Only the reports: a library that hands Eigen objects to instrumented code (the optimizer,
  # the designs) must be instrumented too, or Eigen's aligned allocations are freed out of bounds.
  # And the layers above the engine at -O0 (dmls_input_store_tests too, tests/CMakeLists.txt).
  set_target_properties(dmls_reports PROPERTIES DMLS_UNSANITIZED ON)
  set_target_properties(dmls_study dmls_cli dmls-study dmls_optimizer dmls_design PROPERTIES
                        DMLS_SANITIZED_AT_O0 ON)
  if(TARGET dmls_campaign_mpi)
    set_target_properties(dmls_campaign_mpi PROPERTIES DMLS_SANITIZED_AT_O0 ON)
  endif()
endif()

if(DMLS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DMLS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DMLS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
