# Google Benchmark programs: run by hand (not by ctest), since timings depend on the machine's load.
find_package(benchmark REQUIRED)
if(NOT TARGET sgsoft_test_support)
  message(STATUS "benchmarks need the test support library (SGSOFT_BUILD_TESTS=ON); skipped")
  return()
endif()
add_executable(bench_geodesics bench_geodesics.cpp)
target_link_libraries(bench_geodesics PRIVATE sgsoft_test_support benchmark::benchmark)
