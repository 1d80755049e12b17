# Examples of the PCL-facing API; each runs as a test on the shipped example shapes.
set(SGSOFT_EXAMPLE_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(example dense_correspondence rigid_registration label_transfer scan_registration)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE pcl_sgsoft)
  target_compile_definitions(example_${example} PRIVATE SGSOFT_EXAMPLE_DATA="${SGSOFT_EXAMPLE_DATA}"
                                                      SGSOFT_EXAMPLE_MODELS="${CMAKE_SOURCE_DIR}/models")
  if(SGSOFT_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND example_${example})
  endif()
endforeach()
# Rigid registration uses PCL's registration library (RANSAC rejection, SVD alignment) as any
# PCL program does: pcl_sgsoft itself links only the PCL libraries it needs.
target_link_libraries(example_rigid_registration PRIVATE ${PCL_REGISTRATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES})
# Scan registration also thins the scans (PCL filters), runs PCL's FPFH pipeline beside SGSoft and
# reads PCD viewpoints (PCL io).
target_link_libraries(example_scan_registration PRIVATE ${PCL_REGISTRATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
                      ${PCL_FILTERS_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_IO_LIBRARIES})
