cmake_minimum_required(VERSION 3.20)
project(svgen LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SVGEN_BUILD_TESTS "Build the test suite" ON)

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 even when OpenCV is absent, so the
# library is found directly.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(svgen_oiio INTERFACE)
target_include_directories(svgen_oiio INTERFACE ${OIIO_INCLUDE_DIR})
target_link_libraries(svgen_oiio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off)

# --- Shaders: GLSL compiled to SPIR-V at build time and embedded as uint32_t arrays -------------
file(GLOB SVGEN_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/shaders/*.comp ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
file(GLOB SVGEN_SHADER_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.h ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(SVGEN_SPV_DIR ${CMAKE_BINARY_DIR}/spv)
file(MAKE_DIRECTORY ${SVGEN_SPV_DIR})
set(SVGEN_SPV_HEADERS)
set(SVGEN_SPV_INCLUDES "")
set(SVGEN_SPV_TABLE "")
foreach(src ${SVGEN_SHADER_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(ext ${src} LAST_EXT)
  string(SUBSTRING ${ext} 1 -1 stage)
  set(var spv_${name}_${stage})
  set(out ${SVGEN_SPV_DIR}/${name}_${stage}.h)
  add_custom_command(OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.2 -I${CMAKE_SOURCE_DIR}/shaders
            --vn ${var} -o ${out} ${src}
    DEPENDS ${src} ${SVGEN_SHADER_HEADERS}
    COMMENT "glslangValidator ${name}.${stage}" VERBATIM)
  list(APPEND SVGEN_SPV_HEADERS ${out})
  string(APPEND SVGEN_SPV_INCLUDES "#include \"${name}_${stage}.h\"\n")
  string(APPEND SVGEN_SPV_TABLE "    {\"${name}.${stage}\", ${var}, sizeof(${var})},\n")
endforeach()
configure_file(${CMAKE_SOURCE_DIR}/compute/vk/shader_table.cpp.in ${SVGEN_SPV_DIR}/shader_table.cpp @ONLY)
add_custom_target(svgen_shaders DEPENDS ${SVGEN_SPV_HEADERS})

# --- Core library: generator, adjacency, CPU references, raster passes -------------------------
file(GLOB SVGEN_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/compute/*.cpp ${CMAKE_SOURCE_DIR}/compute/vk/*.cpp ${CMAKE_SOURCE_DIR}/raster/*.cpp)
add_library(svgen_core STATIC ${SVGEN_CORE_SOURCES} ${SVGEN_SPV_DIR}/shader_table.cpp)
add_dependencies(svgen_core svgen_shaders)
target_include_directories(svgen_core PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${SVGEN_SPV_DIR})
target_link_libraries(svgen_core PUBLIC Vulkan::Vulkan glm::glm embree svgen_oiio Threads::Threads)

# --- Scenes and the CLI ---------------------------------------------------------------------------
file(GLOB SVGEN_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/samples/*.cpp)
list(FILTER SVGEN_SCENE_SOURCES EXCLUDE REGEX ".*/samples/main\\.cpp$")
add_library(svgen_app STATIC ${SVGEN_SCENE_SOURCES})
target_link_libraries(svgen_app PUBLIC svgen_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(svgen_app PUBLIC SVGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(svgen ${CMAKE_SOURCE_DIR}/samples/main.cpp)
target_link_libraries(svgen PRIVATE svgen_app)

if(SVGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
