# Third-party dependencies, found once for the whole project.
# Order matters: VTK (pulled by PCL) needs MPI::MPI_C to exist already.
find_package(MPI COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.12 REQUIRED COMPONENTS common io search kdtree features registration)
# VTK renders (pcl_sgsoft_vis only): scenes, and charts for the harness's error curves.
find_package(VTK 9 REQUIRED COMPONENTS IOImage RenderingCore RenderingOpenGL2 InteractionStyle FiltersCore
             ChartsCore ViewsContext2D RenderingContextOpenGL2)
find_package(CGAL 5.4 REQUIRED)
find_package(OpenMP)
find_package(nlohmann_json 3 REQUIRED)
find_package(Torch REQUIRED)
find_package(Threads REQUIRED)
# The BLAS behind Debian's alternatives (OpenBLAS with libopenblas0-pthread): descriptor matching.
find_package(BLAS REQUIRED)
# liblzf (liblzf-dev): unpacks binary_compressed PCD files without PCL's io library.
find_path(LZF_INCLUDE_DIR lzf.h PATH_SUFFIXES liblzf REQUIRED)
find_library(LZF_LIBRARY lzf REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "CGAL's Eigen3 support is required by the heat method")
endif()
