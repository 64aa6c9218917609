# An embedding renderer's view of svgen: a standalone project that finds the installed package,
# makes its own Vulkan instance and device, and draws shadow masks with the public API
# (compute/svgen.h). It links svgen::svgen, svgen::scene (what `svgen render` loads) and
# svgen::view_flags (the same flags), stb for the PNG and nlohmann_json (header only) for --stats;
# never Embree or OpenImageIO.
#
#   cmake -S samples/embed -B build-embed -DCMAKE_PREFIX_PATH=/opt/svgen && cmake --build build-embed
#   build-embed/svgen_embed builtin:default --mask mask.png
cmake_minimum_required(VERSION 3.20)
project(svgen_embed LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(svgen 0.5 REQUIRED)
find_package(Vulkan REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)  # Debian's nlohmann-json3-dev
# Debian's libstb-dev: /usr/include/stb/stb_image_write.h, used header-only.
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

add_executable(svgen_embed main.cpp caller_device.cpp shadow_masks.cpp mask_png.cpp)
target_compile_features(svgen_embed PRIVATE cxx_std_17)
set_target_properties(svgen_embed PROPERTIES CXX_EXTENSIONS OFF)
target_compile_options(svgen_embed PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_include_directories(svgen_embed SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(svgen_embed PRIVATE svgen::svgen svgen::scene svgen::view_flags Vulkan::Vulkan nlohmann_json::nlohmann_json)
