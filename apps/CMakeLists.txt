add_executable(sgsoft_eval sgsoft_eval.cpp)
target_link_libraries(sgsoft_eval PRIVATE pcl_sgsoft)
target_compile_definitions(sgsoft_eval PRIVATE
  SGSOFT_DEFAULT_CACHE_DIR="${SGSOFT_DEFAULT_CACHE_DIR}")
install(TARGETS sgsoft_eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
