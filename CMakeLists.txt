cmake_minimum_required(VERSION 3.20)
project(svgen LANGUAGES CXX VERSION 0.5.0)

# Defaults only when svgen is the top-level project: under add_subdirectory the host's build type
# and flags stay the host's, and every svgen setting below is scoped to svgen's own targets.
set(SVGEN_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(SVGEN_TOP_LEVEL ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

option(SVGEN_BUILD_TESTS "Build the test suite" ${SVGEN_TOP_LEVEL})
option(SVGEN_BUILD_CLI "Build the svgen CLI, scene loaders and the ray-traced reference" ${SVGEN_TOP_LEVEL})
option(SVGEN_BUILD_SCENE "Build svgen::scene (scene loading, view options) and svgen::view_flags (their CLI11 flags)" ${SVGEN_TOP_LEVEL})
option(SVGEN_INSTALL "Install the svgen library, headers and CMake package" ${SVGEN_TOP_LEVEL})
if(SVGEN_BUILD_CLI OR SVGEN_BUILD_TESTS)
  set(SVGEN_BUILD_SCENE ON)
endif()
option(SVGEN_SANITIZE "Build svgen's own targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(SVGEN_FUZZ_DEFAULT OFF)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND SVGEN_BUILD_TESTS)
  set(SVGEN_FUZZ_DEFAULT ON)
endif()
option(SVGEN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; instruments svgen's own targets for coverage)"
       ${SVGEN_FUZZ_DEFAULT})
if(SVGEN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SVGEN_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(SVGEN_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# SVGEN_SANITIZE: ASan + UBSan, every UBSan finding fatal. SVGEN_FUZZ: libFuzzer's coverage
# instrumentation, so the fuzz targets see inside the loaders and adjacency they call. Both are
# compile options of svgen's own targets; the link options are PUBLIC because whatever links an
# instrumented library needs the sanitizer runtimes.
function(svgen_instrument target)
  set(sanitizers)
  if(SVGEN_SANITIZE)
    list(APPEND sanitizers address undefined)
    target_compile_options(${target} PRIVATE -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  endif()
  if(SVGEN_FUZZ AND SVGEN_BUILD_TESTS)
    list(APPEND sanitizers fuzzer-no-link)
  endif()
  if(sanitizers)
    list(JOIN sanitizers "," joined)
    target_compile_options(${target} PRIVATE -fsanitize=${joined})
    target_link_options(${target} PUBLIC -fsanitize=${joined})
  endif()
endfunction()

# Warnings and strict float contraction (bit-identical transforms between passes) for svgen's
# own targets only.
function(svgen_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off)
  svgen_instrument(${target})
endfunction()

# --- Shaders: GLSL compiled to SPIR-V at build time and embedded as uint32_t arrays -------------
# svgen_embed_shaders(TARGET DIR NAMESPACE): every .comp/.vert/.frag in DIR compiled, and OUT_TABLE
# a generated .cpp whose NAMESPACE::findShader(name) returns them (compute/vk/shaders.h). svgen::svgen
# embeds shaders/ (the generator and the stencil stage); the CLI its own, shaders/cli/.
set(SVGEN_SPV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spv)
file(MAKE_DIRECTORY ${SVGEN_SPV_DIR})
function(svgen_embed_shaders target dir namespace out_table)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.comp ${dir}/*.vert ${dir}/*.frag)
  file(GLOB headers CONFIGURE_DEPENDS ${SVGEN_DIR}/shaders/*.h ${SVGEN_DIR}/shaders/*.glsl ${dir}/*.h ${dir}/*.glsl)
  set(spv_headers)
  set(SVGEN_SPV_INCLUDES "")
  set(SVGEN_SPV_TABLE "")
  set(SVGEN_SPV_NAMESPACE ${namespace})
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    get_filename_component(ext ${src} LAST_EXT)
    string(SUBSTRING ${ext} 1 -1 stage)
    set(var spv_${name}_${stage})
    set(out ${SVGEN_SPV_DIR}/${name}_${stage}.h)
    add_custom_command(OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.2 -I${SVGEN_DIR}/shaders
              --vn ${var} -o ${out} ${src}
      DEPENDS ${src} ${headers}
      COMMENT "glslangValidator ${name}.${stage}" VERBATIM)
    list(APPEND spv_headers ${out})
    string(APPEND SVGEN_SPV_INCLUDES "#include \"${name}_${stage}.h\"\n")
    string(APPEND SVGEN_SPV_TABLE "    {\"${name}.${stage}\", ${var}, sizeof(${var})},\n")
  endforeach()
  configure_file(${SVGEN_DIR}/compute/vk/shader_table.cpp.in ${out_table} @ONLY)
  add_custom_target(${target} DEPENDS ${spv_headers})
endfunction()
svgen_embed_shaders(svgen_shaders ${SVGEN_DIR}/shaders svgen::vk ${SVGEN_SPV_DIR}/shader_table.cpp)

# --- svgen::svgen: the generator (compute/) and the stencil stage (raster/); Vulkan only ----------
set(SVGEN_EVAL_SOURCES ${SVGEN_DIR}/samples/eval/raycast.cpp ${SVGEN_DIR}/samples/eval/mask_metric.cpp
                       ${SVGEN_DIR}/samples/eval/image_io.cpp)
file(GLOB SVGEN_CORE_SOURCES CONFIGURE_DEPENDS
  ${SVGEN_DIR}/compute/*.cpp ${SVGEN_DIR}/compute/vk/*.cpp ${SVGEN_DIR}/raster/*.cpp)
add_library(svgen STATIC ${SVGEN_CORE_SOURCES} ${SVGEN_SPV_DIR}/shader_table.cpp)
add_library(svgen::svgen ALIAS svgen)
add_dependencies(svgen svgen_shaders)
svgen_target_defaults(svgen)
# Headers keep their source layout and are included as <svgen/compute/svgen.h>: from include/ in
# an install (the public header and the three it includes), and through a link named svgen to the
# source root in the build tree (add_subdirectory). svgen's own files include by relative path.
set(SVGEN_BUILD_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${SVGEN_BUILD_INCLUDE})
file(CREATE_LINK ${SVGEN_DIR} ${SVGEN_BUILD_INCLUDE}/svgen SYMBOLIC)
target_include_directories(svgen
  PUBLIC $<BUILD_INTERFACE:${SVGEN_DIR}> $<BUILD_INTERFACE:${SVGEN_BUILD_INCLUDE}> $<INSTALL_INTERFACE:include>
  PRIVATE ${SVGEN_SPV_DIR})
# Vulkan headers only: every entry point is loaded through the caller's vkGetInstanceProcAddr
# (compute/vk/dispatch.h), and VK_NO_PROTOTYPES keeps the library off the loader's symbols.
target_link_libraries(svgen PUBLIC Vulkan::Headers glm::glm PRIVATE Threads::Threads)
target_compile_definitions(svgen PRIVATE VK_NO_PROTOTYPES)

# --- svgen::scene: what `svgen render` loads (glTF via tinygltf, OBJ/OFF/STL/PLY, builtin:NAME), the
# view options with the default camera and light, mask naming. svgen::svgen plus tinygltf's
# implementation compiled into scene.cpp (header only, images off), so nothing else to link.
# svgen::view_flags: the same command-line flags, parsed with CLI11 (svgenConfig.cmake looks for it).
set(SVGEN_SCENE_SOURCES
  ${SVGEN_DIR}/samples/scene.cpp ${SVGEN_DIR}/samples/mesh_import.cpp ${SVGEN_DIR}/samples/load_guard.cpp
  ${SVGEN_DIR}/samples/procedural.cpp ${SVGEN_DIR}/samples/scene_spec.cpp ${SVGEN_DIR}/samples/view_options.cpp
  ${SVGEN_DIR}/samples/mask_path.cpp ${SVGEN_DIR}/samples/animation.cpp ${SVGEN_DIR}/samples/gltf_animation.cpp
  ${SVGEN_DIR}/samples/gltf_lights_cameras.cpp ${SVGEN_DIR}/samples/scene_view.cpp ${SVGEN_DIR}/samples/numbers.cpp
  ${SVGEN_DIR}/samples/output_files.cpp ${SVGEN_DIR}/samples/deform.cpp ${SVGEN_DIR}/samples/gltf_extensions.cpp
  ${SVGEN_DIR}/samples/gltf_ext_value.cpp ${SVGEN_DIR}/samples/gltf_meshopt.cpp ${SVGEN_DIR}/samples/gltf_draco.cpp
  ${SVGEN_DIR}/samples/gltf_instancing.cpp ${SVGEN_DIR}/samples/keep_freed_memory.cpp)
set(SVGEN_SCENE_HEADERS
  ${SVGEN_DIR}/samples/scene.h ${SVGEN_DIR}/samples/mesh_import.h ${SVGEN_DIR}/samples/load_guard.h
  ${SVGEN_DIR}/samples/procedural.h ${SVGEN_DIR}/samples/scene_spec.h ${SVGEN_DIR}/samples/view_options.h
  ${SVGEN_DIR}/samples/mask_path.h ${SVGEN_DIR}/samples/usage_error.h ${SVGEN_DIR}/samples/view_flags.h
  ${SVGEN_DIR}/samples/animation.h ${SVGEN_DIR}/samples/scene_lights_cameras.h ${SVGEN_DIR}/samples/scene_view.h
  ${SVGEN_DIR}/samples/numbers.h ${SVGEN_DIR}/samples/output_files.h ${SVGEN_DIR}/samples/deform.h
  ${SVGEN_DIR}/samples/median.h ${SVGEN_DIR}/samples/keep_freed_memory.h)
if(SVGEN_BUILD_SCENE)
  find_package(TinyGLTF REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(meshoptimizer REQUIRED CONFIG)  # libmeshoptimizer-dev: EXT_/KHR_meshopt_compression
  find_package(draco REQUIRED CONFIG)          # libdraco-dev: KHR_draco_mesh_compression
  add_library(svgen_scene STATIC ${SVGEN_SCENE_SOURCES})
  add_library(svgen::scene ALIAS svgen_scene)
  set_target_properties(svgen_scene PROPERTIES EXPORT_NAME scene)
  svgen_target_defaults(svgen_scene)
  # Header-only use: tinygltf's and nlohmann_json's include paths at build time only.
  target_include_directories(svgen_scene SYSTEM PRIVATE $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
  target_include_directories(svgen_scene SYSTEM PRIVATE $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(svgen_scene PUBLIC svgen)
  # The glTF decoders, private: no svgen header includes theirs (a static library still names
  # them in its link interface, so svgenConfig.cmake finds them).
  target_link_libraries(svgen_scene PRIVATE meshoptimizer::meshoptimizer draco::draco)

  add_library(svgen_view_flags STATIC ${SVGEN_DIR}/samples/view_flags.cpp)
  add_library(svgen::view_flags ALIAS svgen_view_flags)
  set_target_properties(svgen_view_flags PROPERTIES EXPORT_NAME view_flags)
  svgen_target_defaults(svgen_view_flags)
  target_link_libraries(svgen_view_flags PUBLIC svgen_scene CLI11::CLI11)
endif()

if(SVGEN_BUILD_CLI OR SVGEN_BUILD_TESTS)
  # Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 even when OpenCV is absent, so
  # the library is found directly.
  find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
  find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
  find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
  add_library(svgen_oiio INTERFACE)
  target_include_directories(svgen_oiio INTERFACE ${OIIO_INCLUDE_DIR})
  target_link_libraries(svgen_oiio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
  find_package(embree 3 REQUIRED)

  # --- svgen_eval: the Embree reference, the mask metric and PNG I/O (CLI and tests only) --------
  add_library(svgen_eval STATIC ${SVGEN_EVAL_SOURCES})
  svgen_target_defaults(svgen_eval)
  target_link_libraries(svgen_eval PUBLIC svgen PRIVATE embree svgen_oiio Threads::Threads)

  # --- Scenes and the CLI -----------------------------------------------------------------------
  file(GLOB SVGEN_APP_SOURCES CONFIGURE_DEPENDS ${SVGEN_DIR}/samples/*.cpp ${SVGEN_DIR}/samples/render/*.cpp)
  list(FILTER SVGEN_APP_SOURCES EXCLUDE REGEX ".*/samples/(main|view_flags)\\.cpp$")
  list(REMOVE_ITEM SVGEN_APP_SOURCES ${SVGEN_SCENE_SOURCES})
  svgen_embed_shaders(svgen_cli_shaders ${SVGEN_DIR}/shaders/cli svgen::cli ${SVGEN_SPV_DIR}/cli_shader_table.cpp)
  add_library(svgen_app STATIC ${SVGEN_APP_SOURCES} ${SVGEN_SPV_DIR}/cli_shader_table.cpp)
  add_dependencies(svgen_app svgen_cli_shaders)
  target_include_directories(svgen_app PRIVATE ${SVGEN_SPV_DIR})
  svgen_target_defaults(svgen_app)
  target_link_libraries(svgen_app PUBLIC svgen svgen_scene svgen_view_flags svgen_eval Vulkan::Vulkan CLI11::CLI11
                        nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(svgen_app PUBLIC SVGEN_SOURCE_DIR="${SVGEN_DIR}")

  add_executable(svgen_cli ${SVGEN_DIR}/samples/main.cpp)
  set_target_properties(svgen_cli PROPERTIES OUTPUT_NAME svgen)
  svgen_target_defaults(svgen_cli)
  target_link_libraries(svgen_cli PRIVATE svgen_app)
endif()

# --- Install: the library, its headers and an svgenConfig.cmake with a version -------------------
if(SVGEN_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS svgen EXPORT svgenTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # svgen::svgen's public header and the three it includes; nothing internal.
  install(FILES ${SVGEN_DIR}/compute/svgen.h ${SVGEN_DIR}/compute/camera.h ${SVGEN_DIR}/compute/error.h
                ${SVGEN_DIR}/compute/mesh.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svgen/compute)
  set(SVGEN_PACKAGE_SCENE ${SVGEN_BUILD_SCENE})  # svgenConfig.cmake: look for CLI11 for svgen::view_flags
  if(SVGEN_BUILD_SCENE)
    install(TARGETS svgen_scene svgen_view_flags EXPORT svgenTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(FILES ${SVGEN_SCENE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svgen/samples)
    # What the scene headers include besides the public ones (the deform kernel's vertex layout).
    install(FILES ${SVGEN_DIR}/compute/text.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svgen/compute)
    install(FILES ${SVGEN_DIR}/shaders/layout_prelude.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svgen/shaders)
    install(FILES ${SVGEN_DIR}/shaders/cli/deform_layout.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svgen/shaders/cli)
  endif()
  install(EXPORT svgenTargets NAMESPACE svgen:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/svgen)
  configure_package_config_file(${SVGEN_DIR}/cmake/svgenConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/svgenConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/svgen)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/svgenConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/svgenConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/svgenConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/svgen)
endif()

if(SVGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
