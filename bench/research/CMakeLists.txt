# Research probes: programs that produced findings recorded in docs/RESEARCH.md. They are kept so
# those findings can be re-measured; nothing else uses them, and they are not part of the tools.

# (input_agreement, the channel-agreement and reliance probe of 2026-12-13/14, is in the
# history at commit 2c23304; its findings are in docs/RESEARCH.md.)

# Whether each shape's map onto a model's reference shape keeps orientation, as read and mirrored.
add_executable(handedness_probe handedness_probe.cpp)
target_link_libraries(handedness_probe PRIVATE pcl_sgsoft)

# How a one-view scan of a validation shape falls apart (k-NN pieces, near-zero Laplacian
# eigenvalues) and whether its estimated normals agree with the mesh's.
add_executable(scan_pieces scan_pieces.cpp)
target_link_libraries(scan_pieces PRIVATE pcl_sgsoft ${PCL_KDTREE_LIBRARIES})

# Which inputs break on a one-view scan: its per-point channels replaced, group by group, by those
# the whole shape gives the same points, and the scan's map onto the whole mesh scored.
add_executable(scan_oracle scan_oracle.cpp)
target_link_libraries(scan_oracle PRIVATE pcl_sgsoft)

# Whether a one-view scan matches better onto virtual one-view scans of the target (8 headings)
# than onto the whole target, and whether descriptor scores pick the right view.
add_executable(view_probe view_probe.cpp)
target_link_libraries(view_probe PRIVATE pcl_sgsoft)

# What kind of error a one-view scan's map makes: right, mirrored, matched onto the other face, or
# elsewhere, per pair.
add_executable(scan_sides scan_sides.cpp)
target_link_libraries(scan_sides PRIVATE pcl_sgsoft)

# Whether the orientation score separates right maps from mirrored ones on meshes, clouds and scans.
add_executable(orientation_truth orientation_truth.cpp)
target_link_libraries(orientation_truth PRIVATE pcl_sgsoft)

# The harness's partial-mode scans as PLY files with ground truth, to run the apps on them.
add_executable(scan_files scan_files.cpp)
target_link_libraries(scan_files PRIVATE pcl_sgsoft)
