# Installs the library with a CMake package config so that other projects can
#   find_package(pcl_sgsoft) and link pcl_sgsoft::pcl_sgsoft.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS pcl_sgsoft EXPORT pcl_sgsoftTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pcl_sgsoft_train EXPORT pcl_sgsoftTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS pcl_sgsoft_baselines EXPORT pcl_sgsoftTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS pcl_sgsoft_vis EXPORT pcl_sgsoftTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY pcl_sgsoft/include/pcl_sgsoft DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The shipped models, found by defaultModelPath() relative to the installed library.
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_sgsoft/models FILES_MATCHING PATTERN "*.sgsoft" PATTERN "stages" EXCLUDE)
install(EXPORT pcl_sgsoftTargets NAMESPACE pcl_sgsoft::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_sgsoft)

configure_package_config_file(cmake/pcl_sgsoftConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_sgsoftConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_sgsoft)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcl_sgsoftConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcl_sgsoftConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pcl_sgsoftConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_sgsoft)
