cmake_minimum_required(VERSION 3.18)
# C is enabled because VTK 9.1's CMake config asks for MPI::MPI_C.
project(pcl_sgsoft VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# PCL 1.13 is compiled as C++14: with C++17 over-aligned new, Eigen members of
# PCL classes would be allocated differently on the two sides and crash.
add_compile_definitions(EIGEN_HAS_CXX17_OVERALIGN=0)

option(SGSOFT_BUILD_TESTS "Build the tests" ON)
option(SGSOFT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SGSOFT_BUILD_APPS "Build the applications" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
# Installed apps and libraries find the libraries installed beside them, from any prefix.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(SGSoftSanitizers)
include(SGSoftDependencies)

# Caches (geodesic matrices, descriptors) live in the build tree by default,
# never next to the read-only data.
set(SGSOFT_DEFAULT_CACHE_DIR "${CMAKE_BINARY_DIR}/cache" CACHE PATH "Default cache directory")
# The MakeHuman assets (CC0) the generator reads; read-only, never copied into the repository.
set(SGSOFT_DEFAULT_MAKEHUMAN_DIR "${CMAKE_SOURCE_DIR}/../shared/data/MakeHuman" CACHE PATH "MakeHuman data folder")

# The model the apps and pcl::SGSoftFeatureEstimation use when none is named: the one that
# scores better on FAUST_a and TOSCA humans (see docs/BENCHMARKS.md).
set(SGSOFT_DEFAULT_MODEL "human.sgsoft" CACHE STRING "File name (in models/) of the default model")

add_subdirectory(pcl_sgsoft)
if(SGSOFT_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SGSOFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
option(SGSOFT_BUILD_EXAMPLES "Build the examples" ON)
if(SGSOFT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SGSOFT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SGSOFT_BUILD_FUZZERS)
  if(NOT SGSOFT_BUILD_TESTS)
    message(FATAL_ERROR "SGSOFT_BUILD_FUZZERS needs SGSOFT_BUILD_TESTS (the fuzzers share the readers and shapes of test/)")
  endif()
  add_subdirectory(fuzz)
endif()

include(SGSoftPackaging)
