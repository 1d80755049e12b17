find_package(GTest REQUIRED)
include(GoogleTest)

# Shapes and datasets generated for tests; the benchmark meshes are never used here.
add_library(sgsoft_test_support STATIC support/test_shapes.cpp support/tiny_benchmark.cpp)
sgsoft_cgal_sources(support/test_shapes.cpp test_geodesics.cpp)
# Tests also use PCL's registration classes and the FPFH/SHOT baselines.
target_link_libraries(sgsoft_test_support PUBLIC pcl_sgsoft pcl_sgsoft_baselines ${PCL_LIBRARIES} CGAL::CGAL)

set(SGSOFT_TESTS
  test_surface_io
  test_surface_properties
  test_geodesics
  test_sampling_grouping
  test_matching_metric
  test_evaluation
  test_descriptors
  test_field
  test_model
  test_training
  test_feature
  test_synth
  test_registration
  test_point_clouds
  test_handedness
  test_map_refinement
  test_bad_input
  test_reliability
  test_working_proxy
  test_deformation_transfer
  test_virtual_scanner
)
foreach(name ${SGSOFT_TESTS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sgsoft_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SGSOFT_TEST_MAKEHUMAN_DIR="${SGSOFT_DEFAULT_MAKEHUMAN_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
# Training, and the check that the Eigen inference path computes what LibTorch's modules do.
target_link_libraries(test_training PRIVATE pcl_sgsoft_train ${TORCH_LIBRARIES})
target_include_directories(test_training PRIVATE ${CMAKE_SOURCE_DIR}/pcl_sgsoft/src)

# An independent implementation of the metric, used to check the harness's saved maps.
add_executable(independent_metric tools/independent_metric.cpp)
target_link_libraries(independent_metric PRIVATE pcl_sgsoft nlohmann_json::nlohmann_json)

add_executable(make_tiny_benchmark tools/make_tiny_benchmark.cpp)
target_link_libraries(make_tiny_benchmark PRIVATE sgsoft_test_support)

# The harness end to end: run sgsoft_eval with --save-maps, then re-score the maps independently.
add_test(NAME harness_maps_match_independent_metric
  COMMAND ${CMAKE_COMMAND}
    -DEVAL=$<TARGET_FILE:sgsoft_eval> -DCHECK=$<TARGET_FILE:independent_metric>
    -DMAKE=$<TARGET_FILE:make_tiny_benchmark> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/harness_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/harness_check.cmake)

# The smoke configuration from the command line, on a generated dataset.
add_test(NAME smoke_training_config_runs
  COMMAND ${CMAKE_COMMAND}
    -DTRAIN=$<TARGET_FILE:sgsoft_train> -DMAKE=$<TARGET_FILE:make_tiny_benchmark>
    -DCONFIG=${CMAKE_SOURCE_DIR}/configs/smoke.json -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke_cli
    -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_training.cmake)
set_tests_properties(smoke_training_config_runs PROPERTIES TIMEOUT 600)

# A configuration with stages: one command runs its curriculum, a rerun skips finished stages.
add_test(NAME smoke_training_stages_chain
  COMMAND ${CMAKE_COMMAND}
    -DTRAIN=$<TARGET_FILE:sgsoft_train> -DMAKE=$<TARGET_FILE:make_tiny_benchmark>
    -DCONFIG=${CMAKE_SOURCE_DIR}/configs/smoke_stages.json -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke_stages
    -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_stages.cmake)
set_tests_properties(smoke_training_stages_chain PROPERTIES TIMEOUT 600)

# The library's folders depend on each other one way (the order is in the script and CONTRIBUTING.md).
add_test(NAME library_dependency_order
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR}/pcl_sgsoft -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_order_check.cmake)

add_test(NAME eval_rejects_unknown_method COMMAND sgsoft_eval --method nope --dataset .)
set_tests_properties(eval_rejects_unknown_method PROPERTIES WILL_FAIL TRUE)

# find_package(pcl_sgsoft) from a separate project against an installed copy.
add_test(NAME consumer_project_builds_against_install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_check -DDATA=${CMAKE_SOURCE_DIR}/examples/data
    "-DCONSUMER_FLAGS=${SGSOFT_SANITIZER_FLAGS_STRING}"
    # The library's compiler: under ASan, GCC and clang disagree on whether malloc aligns for
    # Eigen (GCC defines __SANITIZE_ADDRESS__, clang does not), and memory one allocates the
    # other frees wrongly.
    -DCONSUMER_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_check.cmake)
set_tests_properties(consumer_project_builds_against_install PROPERTIES TIMEOUT 900)

# The apps on the shipped example shapes (map format, colours, labels, clear errors).
add_test(NAME apps_match_and_transfer_labels
  COMMAND ${CMAKE_COMMAND}
    -DMATCH=$<TARGET_FILE:sgsoft_match> -DTRANSFER=$<TARGET_FILE:sgsoft_transfer_labels>
    -DDEFORM=$<TARGET_FILE:sgsoft_deformation_transfer>
    -DDESCRIBE=$<TARGET_FILE:sgsoft_describe> -DZERO_SHOT=${CMAKE_SOURCE_DIR}/models/zero_shot.sgsoft
    -DSECOND_MODEL=${CMAKE_SOURCE_DIR}/models/zero_shot.sgsoft -DMODEL=${CMAKE_SOURCE_DIR}/models/human.sgsoft
    -DDATA=${CMAKE_SOURCE_DIR}/examples/data -DWORK=${CMAKE_CURRENT_BINARY_DIR}/apps_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/apps_check.cmake)

# sgsoft_view's headless screenshot is a real render (under xvfb-run).
add_executable(check_screenshot tools/check_screenshot.cpp)
target_link_libraries(check_screenshot PRIVATE VTK::IOImage VTK::CommonCore VTK::CommonDataModel)
add_test(NAME view_screenshot_is_a_real_render
  COMMAND ${CMAKE_COMMAND}
    -DVIEW=$<TARGET_FILE:sgsoft_view> -DCHECK=$<TARGET_FILE:check_screenshot>
    -DBLANK=${CMAKE_CURRENT_SOURCE_DIR}/data/blank.png
    -DDATA=${CMAKE_SOURCE_DIR}/examples/data -DWORK=${CMAKE_CURRENT_BINARY_DIR}/view_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/view_check.cmake)

# The readers the fuzzers drive (fuzz/), and every input they ever crashed on, replayed.
add_library(sgsoft_fuzz_readers STATIC ${CMAKE_SOURCE_DIR}/fuzz/fuzz_readers.cpp)
target_link_libraries(sgsoft_fuzz_readers PUBLIC pcl_sgsoft)
add_executable(test_fuzz_regressions test_fuzz_regressions.cpp)
target_link_libraries(test_fuzz_regressions PRIVATE sgsoft_fuzz_readers sgsoft_test_support GTest::gtest_main)
target_compile_definitions(test_fuzz_regressions PRIVATE SGSOFT_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz")
gtest_discover_tests(test_fuzz_regressions DISCOVERY_TIMEOUT 60)

# sgsoft_synth --out: the generated bodies and their files, scored as a benchmark by sgsoft_eval.
add_test(NAME synth_writes_bodies
  COMMAND ${CMAKE_COMMAND} -DSYNTH=$<TARGET_FILE:sgsoft_synth> -DMAKEHUMAN=${SGSOFT_DEFAULT_MAKEHUMAN_DIR}
    -DEVAL=$<TARGET_FILE:sgsoft_eval>
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/synth_check -P ${CMAKE_CURRENT_SOURCE_DIR}/synth_check.cmake)

# sgsoft_batch: one process, two MPI ranks, killed and resumed, shards.
add_test(NAME batch_mpi_resume_and_shards
  COMMAND ${CMAKE_COMMAND} -DBATCH=$<TARGET_FILE:sgsoft_batch> -DSYNTH=$<TARGET_FILE:sgsoft_synth>
    -DMAKEHUMAN=${SGSOFT_DEFAULT_MAKEHUMAN_DIR} -DTEMPLATE=${CMAKE_SOURCE_DIR}/examples/data/human_a.off
    -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DINDEX=$<TARGET_FILE:sgsoft_index> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/batch_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/batch_check.cmake)
set_tests_properties(batch_mpi_resume_and_shards PROPERTIES TIMEOUT 900)

# Under the sanitizers: the GL driver VTK renders with and OpenMPI's components are loaded with
# dlopen and unloaded before exit, so LeakSanitizer cannot name (or suppress) the leaks it finds
# in them; these two tests run with leak detection off (every other check stays on).
if(SGSOFT_SANITIZE OR SGSOFT_BUILD_FUZZERS)
  set_tests_properties(view_screenshot_is_a_real_render batch_mpi_resume_and_shards PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=1")
endif()
