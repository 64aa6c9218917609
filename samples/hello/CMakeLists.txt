# svgen's hello world: a cube's shadow on a ground quad, drawn with the public API
# (compute/svgen.h) on a headless Vulkan device of its own, written as an R8 shadow mask PNG.
# Needs the installed svgen package, Vulkan and stb's stb_image_write.h (Debian: libstb-dev).
#
#   cmake -S samples/hello -B build-hello -DCMAKE_PREFIX_PATH=/opt/svgen && cmake --build build-hello
#   build-hello/svgen_hello hello_mask.png
cmake_minimum_required(VERSION 3.20)
project(svgen_hello LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(svgen 0.5 REQUIRED)
find_package(Vulkan REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

add_executable(svgen_hello main.cpp)
target_compile_features(svgen_hello PRIVATE cxx_std_17)
target_compile_options(svgen_hello PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_include_directories(svgen_hello SYSTEM PRIVATE ${STB_INCLUDE_DIR})
# svgen loads Vulkan through the vkGetInstanceProcAddr it is given: the loader is ours to link.
target_link_libraries(svgen_hello PRIVATE svgen::svgen Vulkan::Vulkan)
