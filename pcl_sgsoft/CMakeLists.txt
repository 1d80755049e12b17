# The pcl_sgsoft library. One source file per public header; CGAL stays in
# the .cpp files (except the opt-in mesh/cgal_conversions.h).
add_library(pcl_sgsoft SHARED
  src/mesh/surface_io.cpp
  src/mesh/header_checks.cpp
  src/mesh/raw_readers.cpp
  src/mesh/surface_validation.cpp
  src/mesh/surface_properties.cpp
  src/mesh/pcl_conversions.cpp
  src/mesh/cgal_conversions.cpp
  src/mesh/vertex_split.cpp
  src/mesh/vertex_subset.cpp
  src/mesh/local_triangulation.cpp
  src/mesh/working_proxy.cpp
  src/mesh/vertex_colours.cpp
  src/geodesics/geodesic_solver.cpp
  src/geodesics/heat_method.cpp
  src/geodesics/heat_operators.cpp
  src/geodesics/graph_geodesics.cpp
  src/geodesics/farthest_point_sampling.cpp
  src/geodesics/grouping.cpp
  src/geodesics/centre_directions.cpp
  src/blas_threads.cpp
  src/blas_product.cpp
  src/descriptors/descriptor_matching.cpp
  src/registration/map_orientation.cpp
  src/registration/spectral_refinement.cpp
  src/registration/cell_search.cpp
  src/registration/dense_map.cpp
  src/registration/map_consistency.cpp
  src/registration/lifted_map.cpp
  src/registration/deformation_transfer.cpp
  src/registration/sgsoft_registration.cpp
  src/descriptors/laplacian.cpp
  src/descriptors/spectral_descriptors.cpp
  src/descriptors/local_frame_descriptors.cpp
  src/descriptors/orientation_descriptors.cpp
  src/model/shape_inputs.cpp
  src/model/model_config.cpp
  src/model/descriptor_file.cpp
  src/model/network_tensors.cpp
  src/model/eigen_network.cpp
  src/model/sgsoft_model.cpp
  src/field/correspondence_field.cpp
  src/train/training_data.cpp
  src/train/input_cache.cpp
  src/train/mapped_set.cpp
  src/train/synthetic_set.cpp
  src/train/train_config.cpp
  src/field/template_parts.cpp
  src/eval/geodesic_error.cpp
  src/eval/benchmark_dataset.cpp
  src/eval/distance_cache.cpp
  src/eval/descriptor_method.cpp
  src/eval/spectral_methods.cpp
  src/eval/sgsoft_method.cpp
  src/features/sgsoft_feature.cpp
  src/point_types.cpp
  src/atomic_file.cpp
  src/eval/evaluation.cpp
  src/eval/report.cpp
  src/synth/makehuman_assets.cpp
  src/synth/human_generator.cpp
  src/synth/body_sampler.cpp
  src/synth/augmentation.cpp
  src/synth/human_template.cpp
  src/synth/virtual_scanner.cpp
)
add_library(pcl_sgsoft::pcl_sgsoft ALIAS pcl_sgsoft)
sgsoft_cgal_sources(src/synth/virtual_scanner.cpp src/mesh/cgal_conversions.cpp src/mesh/working_proxy.cpp src/synth/augmentation.cpp src/geodesics/heat_method.cpp)

target_include_directories(pcl_sgsoft PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(pcl_sgsoft SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(pcl_sgsoft
  PRIVATE ${CMAKE_DL_LIBS}
  PUBLIC Eigen3::Eigen ${PCL_COMMON_LIBRARIES} ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} FLANN::FLANN
  PRIVATE CGAL::CGAL CGAL::Eigen3_support nlohmann_json::nlohmann_json Threads::Threads ${LZF_LIBRARY})
# Not PCL's io library: the library reads every format itself (mesh/raw_readers.cpp), and libpcl_io
# loads VTK and about forty more libraries, 0.04 s at the start of every program. Programs that
# use pcl::io themselves link ${PCL_IO_LIBRARIES}.
target_include_directories(pcl_sgsoft SYSTEM PRIVATE ${LZF_INCLUDE_DIR})
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_sgsoft PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_definitions(pcl_sgsoft PUBLIC EIGEN_HAS_CXX17_OVERALIGN=0)
# Where the shipped models live (the source tree; an install copies them to share/).
target_compile_definitions(pcl_sgsoft PRIVATE SGSOFT_MODELS_DIR="${CMAKE_SOURCE_DIR}/models"
                                              SGSOFT_DEFAULT_MODEL="${SGSOFT_DEFAULT_MODEL}")
target_compile_options(pcl_sgsoft PRIVATE -Wall -Wextra)
# Inline functions and template instantiations (Eigen, CGAL, the standard library) stay inside the
# library: it exports 1,659 symbols instead of 3,295, its own API. (Start-up time did not change
# measurably: PCL's libraries hold most of what the dynamic loader resolves.)
set_target_properties(pcl_sgsoft PROPERTIES VISIBILITY_INLINES_HIDDEN ON)
# Every symbol resolved inside the library or its own dependencies (a missing definition fails here,
# not in whichever program happens to load a library that defines it).
target_link_options(pcl_sgsoft PRIVATE -Wl,--no-undefined)

# PCL's FPFH and SHOT as benchmark baselines, apart from the core library: PCL's features
# library alone adds about 0.06 s (116k symbol relocations) to the start of every program that
# loads it, and describing or matching shapes never needs it. PCL's registration templates are
# header-only for the classes pcl_sgsoft extends; programs that use more of it link it themselves.
add_library(pcl_sgsoft_baselines SHARED src/eval/pcl_baselines.cpp)
add_library(pcl_sgsoft::pcl_sgsoft_baselines ALIAS pcl_sgsoft_baselines)
target_link_libraries(pcl_sgsoft_baselines PUBLIC pcl_sgsoft PRIVATE ${PCL_FEATURES_LIBRARIES})
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_sgsoft_baselines PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(pcl_sgsoft_baselines PRIVATE -Wall -Wextra)

# Training: the only library that links LibTorch. Inference (SGSoftModel::describe) runs the
# network in Eigen inside pcl_sgsoft, so that programs that only describe and match shapes do
# not pay LibTorch's start-up (0.65 s and 286 shared libraries on a 2-core machine).
add_library(pcl_sgsoft_train SHARED
  src/model/sgsoft_network.cpp
  src/model/threading.cpp
  src/train/torch_bridge.cpp
  src/train/trainer.cpp
)
add_library(pcl_sgsoft::pcl_sgsoft_train ALIAS pcl_sgsoft_train)
target_link_libraries(pcl_sgsoft_train PUBLIC pcl_sgsoft
  PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json Threads::Threads BLAS::BLAS)
target_compile_options(pcl_sgsoft_train PRIVATE -Wall -Wextra)

# Rendering (windows and PNG screenshots) in its own library, so that users of the
# core library do not need VTK's rendering and windowing modules.
add_library(pcl_sgsoft_vis SHARED src/vis/shape_scene.cpp src/vis/line_plot.cpp)
add_library(pcl_sgsoft::pcl_sgsoft_vis ALIAS pcl_sgsoft_vis)
target_link_libraries(pcl_sgsoft_vis PUBLIC pcl_sgsoft
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage VTK::FiltersCore
          VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2)
vtk_module_autoinit(TARGETS pcl_sgsoft_vis MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingContextOpenGL2)
target_compile_options(pcl_sgsoft_vis PRIVATE -Wall -Wextra)
