# Command lines (CLI11) and the helpers the apps share.
find_package(CLI11 REQUIRED)
add_library(sgsoft_app_support STATIC app_support.cpp cli.cpp described_files.cpp)
target_link_libraries(sgsoft_app_support PUBLIC pcl_sgsoft CLI11::CLI11)

foreach(app sgsoft_eval sgsoft_train sgsoft_describe)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sgsoft_app_support)
  if(app STREQUAL "sgsoft_train")
    target_link_libraries(${app} PRIVATE pcl_sgsoft_train) # the only app with LibTorch
  endif()
  if(app STREQUAL "sgsoft_eval")
    target_link_libraries(${app} PRIVATE pcl_sgsoft_vis pcl_sgsoft_baselines) # the error-curve PNG; FPFH, SHOT
  endif()
  target_compile_definitions(${app} PRIVATE SGSOFT_DEFAULT_CACHE_DIR="${SGSOFT_DEFAULT_CACHE_DIR}")
  install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# Matching does not draw: sgsoft_match links no rendering library (VTK's start-up is not paid
# by a match); apps that render link the visualisation library as well.
foreach(app sgsoft_match sgsoft_deformation_transfer)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sgsoft_app_support)
  install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
foreach(app sgsoft_transfer_labels)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sgsoft_app_support pcl_sgsoft_vis)
  install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
add_executable(sgsoft_view sgsoft_view.cpp)
target_link_libraries(sgsoft_view PRIVATE sgsoft_app_support pcl_sgsoft_vis)
install(TARGETS sgsoft_view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(app sgsoft_synth)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sgsoft_app_support pcl_sgsoft_vis nlohmann_json::nlohmann_json)
  target_compile_definitions(${app} PRIVATE SGSOFT_DEFAULT_MAKEHUMAN_DIR="${SGSOFT_DEFAULT_MAKEHUMAN_DIR}"
                                            SGSOFT_DEFAULT_CACHE_DIR="${SGSOFT_DEFAULT_CACHE_DIR}")
  install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# The batch job: MPI (Debian's OpenMPI, already found for VTK) shares the shapes out under mpirun.
find_package(MPI REQUIRED COMPONENTS C)
add_executable(sgsoft_batch sgsoft_batch.cpp batch_job.cpp work_queue.cpp)
target_link_libraries(sgsoft_batch PRIVATE sgsoft_app_support MPI::MPI_C)
install(TARGETS sgsoft_batch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The repository index: FAISS (Debian's libfaiss-dev).
find_package(faiss REQUIRED)
add_executable(sgsoft_index sgsoft_index.cpp repository_index.cpp)
target_link_libraries(sgsoft_index PRIVATE sgsoft_app_support faiss nlohmann_json::nlohmann_json)
install(TARGETS sgsoft_index RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
