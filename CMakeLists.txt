cmake_minimum_required(VERSION 3.20)
project(vfsolve VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VFSOLVE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VFSOLVE_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(VFSOLVE_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer, halt on error" OFF)
option(VFSOLVE_FUZZ "libFuzzer targets in fuzz/ (clang; implies VFSOLVE_SANITIZE)" OFF)
include(cmake/sanitizers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tinyobjloader REQUIRED)  # Debian libtinyobjloader-dev, for `mesh` OBJ files

# One library for the executable and the tests.
file(GLOB VFSOLVE_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_SOURCE_DIR}/solver/*.cpp
  ${CMAKE_SOURCE_DIR}/io/*.cpp
  ${CMAKE_SOURCE_DIR}/validation/*.cpp)
add_library(vfsolve_core STATIC ${VFSOLVE_CORE_SOURCES})
# Installed headers keep their folders under include/vfsolve (cmake/package.cmake).
target_include_directories(vfsolve_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/vfsolve> $<INSTALL_INTERFACE:include>)
target_link_libraries(vfsolve_core PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp
  OpenMP::OpenMP_CXX hdf5::hdf5)
# hdf5::hdf5 carries HDF5's definitions; the validation folder is for this build only.
target_compile_definitions(vfsolve_core PUBLIC
  $<BUILD_INTERFACE:VFSOLVE_VALIDATION_DIR="${CMAKE_SOURCE_DIR}/validation">)
# The mesh reader is an implementation detail: not part of the installed interface.
target_link_libraries(vfsolve_core PRIVATE tinyobjloader::tinyobjloader_double)
target_compile_options(vfsolve_core PRIVATE -Wall -Wextra)
# The far-field rule loop takes square roots across a run of patches: without
# errno (never read there) they vectorise instead of calling sqrt per lane.
set_source_files_properties(${CMAKE_SOURCE_DIR}/solver/far_field.cpp PROPERTIES
  COMPILE_OPTIONS -fno-math-errno)
if(VFSOLVE_NATIVE)
  target_compile_options(vfsolve_core PRIVATE -march=native)
endif()

file(GLOB VFSOLVE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(vfsolve ${VFSOLVE_APP_SOURCES})
target_link_libraries(vfsolve PRIVATE vfsolve_core CLI11::CLI11)
target_compile_options(vfsolve PRIVATE -Wall -Wextra)
include(cmake/package.cmake)

if(VFSOLVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VFSOLVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(vfsolve_tests ${VFSOLVE_TEST_SOURCES})
  target_link_libraries(vfsolve_tests PRIVATE vfsolve_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(vfsolve_tests PRIVATE
    VFSOLVE_EXE="$<TARGET_FILE:vfsolve>"
    VFSOLVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(vfsolve_tests vfsolve)
  if(VFSOLVE_SANITIZE OR VFSOLVE_FUZZ)
    # See tests/asan.supp; the tests' vfsolve children inherit it.
    gtest_discover_tests(vfsolve_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/asan.supp:detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  else()
    gtest_discover_tests(vfsolve_tests DISCOVERY_TIMEOUT 60)
  endif()
  include(cmake/example_tests.cmake)
endif()

if(VFSOLVE_FUZZ)
  add_subdirectory(fuzz)
endif()


# Benchmarks (not tests): `cmake --build build --target vfsolve_bench kernel_bench`.
option(VFSOLVE_BUILD_BENCH "Build the benchmarks in bench/" ON)
if(VFSOLVE_BUILD_BENCH)
  add_executable(vfsolve_bench EXCLUDE_FROM_ALL bench/scenes_bench.cpp)
  target_link_libraries(vfsolve_bench PRIVATE vfsolve_core)
  # The far-field rule's constant against measured Gauss errors (docs/accuracy.md).
  add_executable(far_rule_ratios EXCLUDE_FROM_ALL bench/far_rule_ratios.cpp)
  target_include_directories(far_rule_ratios PRIVATE ${CMAKE_SOURCE_DIR})
  # A pipe tilted a little over a plate against its reference (docs/accuracy.md).
  add_executable(tilted_pipe_sweep EXCLUDE_FROM_ALL bench/tilted_pipe_sweep.cpp)
  target_link_libraries(tilted_pipe_sweep PRIVATE vfsolve_core)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(kernel_bench EXCLUDE_FROM_ALL bench/kernel_bench.cpp)
    target_link_libraries(kernel_bench PRIVATE vfsolve_core benchmark::benchmark)
  endif()
endif()

# Obstruction benchmark (docs/obstruction.md): built, never run by ctest.
add_executable(vfsolve_bench_obstruction EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/obstruction_bench.cpp)
target_link_libraries(vfsolve_bench_obstruction PRIVATE vfsolve_core)
