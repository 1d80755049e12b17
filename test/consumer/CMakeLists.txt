# A separate project that uses an installed pcl_sgsoft, as a user's project would.
cmake_minimum_required(VERSION 3.18)
project(sgsoft_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_sgsoft REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pcl_sgsoft::pcl_sgsoft)
