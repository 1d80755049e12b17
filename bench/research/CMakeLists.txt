# Research probes: programs that produced findings recorded in docs/RESEARCH.md. They are kept so
# those findings can be re-measured; nothing else uses them, and they are not part of the tools.

# Agreement of the network inputs at ground-truth correspondences, and the map error with
# channel groups held constant (what a model rests on).
add_executable(input_agreement input_agreement.cpp)
target_link_libraries(input_agreement PRIVATE pcl_sgsoft)

# Whether each shape's map onto a model's reference shape keeps orientation, as read and mirrored.
add_executable(handedness_probe handedness_probe.cpp)
target_link_libraries(handedness_probe PRIVATE pcl_sgsoft)
