# Benchmark programs: run by hand (not by ctest), since timings depend on the machine's load.

# Every program parses its options with CLI11.
find_package(CLI11 REQUIRED)

# One SGSoft pair end to end, with the time split and peak memory.
add_executable(time_pair time_pair.cpp)
target_link_libraries(time_pair PRIVATE pcl_sgsoft Threads::Threads CLI11::CLI11)

# One shape's inputs and network pass, stage by stage on one thread.
add_executable(time_shape time_shape.cpp)
target_link_libraries(time_shape PRIVATE pcl_sgsoft CLI11::CLI11)

# Deformation transfer against ground truth on generated bodies (true, SGSoft and FPFH maps).
if(TARGET sgsoft_app_support)
  add_executable(deformation_transfer_check deformation_transfer_check.cpp)
  target_link_libraries(deformation_transfer_check PRIVATE sgsoft_app_support pcl_sgsoft_baselines CLI11::CLI11)
  target_compile_definitions(deformation_transfer_check PRIVATE SGSOFT_DEFAULT_MAKEHUMAN_DIR="${SGSOFT_DEFAULT_MAKEHUMAN_DIR}")
endif()

# Single-view and partial scans of FAUST_r test shapes matched to full shapes (every method).
if(TARGET sgsoft_app_support)
  add_executable(scan_benchmark scan_benchmark.cpp)
  target_link_libraries(scan_benchmark PRIVATE sgsoft_app_support pcl_sgsoft_baselines CLI11::CLI11)
endif()

# Rigid registration of overlapping single-view scans: SGSoft + RANSAC + ICP against FPFH +
# SampleConsensusPrerejective + ICP (the pipelines of examples/scan_registration_pipeline.h).
add_executable(scan_registration scan_registration.cpp)
target_link_libraries(scan_registration PRIVATE pcl_sgsoft CLI11::CLI11 ${PCL_REGISTRATION_LIBRARIES}
                      ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_FILTERS_LIBRARIES})

# PCL FPFH matching of a pair, the baseline of scripts/bench_real_inputs.sh.
add_executable(match_fpfh match_fpfh.cpp)
target_link_libraries(match_fpfh PRIVATE pcl_sgsoft_baselines CLI11::CLI11)

# Recall and cost of the coarse-to-fine search through working proxies against exact search.
add_executable(lifted_recall lifted_recall.cpp)
target_link_libraries(lifted_recall PRIVATE pcl_sgsoft CLI11::CLI11)

# Google Benchmark: geodesics against vertex count (needs the test shapes).
find_package(benchmark REQUIRED)
if(TARGET sgsoft_test_support)
  add_executable(bench_geodesics bench_geodesics.cpp)
  target_link_libraries(bench_geodesics PRIVATE sgsoft_test_support benchmark::benchmark)
else()
  message(STATUS "bench_geodesics needs the test support library (SGSOFT_BUILD_TESTS=ON); skipped")
endif()

# Cost of the MakeHuman template and its correspondence field S~ at several resolutions.
add_executable(field_stats field_stats.cpp)
target_link_libraries(field_stats PRIVATE pcl_sgsoft)
target_compile_definitions(field_stats PRIVATE SGSOFT_DEFAULT_MAKEHUMAN_DIR="${SGSOFT_DEFAULT_MAKEHUMAN_DIR}")

# How meshes are triangulated (density gradient, triangle shape, valences), and benchmark shapes
# re-triangulated with their ground truth carried (discretisation robustness).
add_executable(triangulation_probe triangulation_probe.cpp)
target_link_libraries(triangulation_probe PRIVATE pcl_sgsoft)

# One-off research probes behind the findings in docs/RESEARCH.md.
add_subdirectory(research)
