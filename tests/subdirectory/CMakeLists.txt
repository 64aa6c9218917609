# A host project that takes svgen in with add_subdirectory (not find_package): only svgen::svgen,
# none of svgen's CLI or tests, the host's own build type and flags, no Vulkan loader linked.
cmake_minimum_required(VERSION 3.21)
project(svgen_subdirectory_host CXX)
set(SVGEN_SOURCE "" CACHE PATH "svgen's source root")
add_subdirectory(${SVGEN_SOURCE} svgen)
foreach(var SVGEN_BUILD_CLI SVGEN_BUILD_TESTS)
  if(${var})
    message(FATAL_ERROR "${var} is on in an add_subdirectory build")
  endif()
endforeach()
add_executable(host host.cpp)
target_link_libraries(host PRIVATE svgen::svgen)
