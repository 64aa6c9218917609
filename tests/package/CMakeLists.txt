# A consumer of the installed svgen package, as an embedding renderer would build against it:
# find_package(svgen) only, no svgen source tree, no Embree or OpenImageIO.
cmake_minimum_required(VERSION 3.20)
project(svgen_package_consumer LANGUAGES CXX)
find_package(svgen 0.5 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE svgen::svgen)
