find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SVGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# The API tests' caller device is samples/embed's own (made without svgen).
add_executable(svgen_tests ${SVGEN_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/samples/embed/caller_device.cpp
                           ${PROJECT_SOURCE_DIR}/samples/embed/shadow_masks.cpp)
# The glTF encoders make the compressed test files at test time (tests/gltf_encode_util.cpp).
target_link_libraries(svgen_tests PRIVATE svgen_app GTest::gtest GTest::gtest_main meshoptimizer::meshoptimizer draco::draco)
target_compile_options(svgen_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
svgen_instrument(svgen_tests)
target_compile_definitions(svgen_tests PRIVATE
  SVGEN_CLI_PATH="$<TARGET_FILE:svgen_cli>" SVGEN_TEST_OUT="${PROJECT_BINARY_DIR}/test-out")
add_dependencies(svgen_tests svgen_cli)

# Lavapipe everywhere, validation on: GPU tests fail on any validation message.
set(SVGEN_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "MESA_VK_IGNORE_CONFORMANCE_WARNING=1"
  "SVGEN_VALIDATION=1"
  "LP_NUM_THREADS=2")
if(SVGEN_SANITIZE)
  # Every finding fails its test: UBSan aborts (-fno-sanitize-recover), ASan too, and LeakSanitizer
  # reports leaks at exit. hostile_input_test.cpp drops its memory bounds (SVGEN_SANITIZED).
  target_compile_definitions(svgen_tests PRIVATE SVGEN_SANITIZED=1)
  set(SVGEN_ASAN_OPTIONS "detect_stack_use_after_return=1:check_initialization_order=1")
  list(APPEND SVGEN_TEST_ENV
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt:print_suppressions=0")
  # Tests that create a Vulkan device run without leak checks: the loader and Mesa leave small
  # allocations behind from libraries they have already unloaded, so LeakSanitizer sees an
  # "<unknown module>" that no suppression can name. ASan's other checks stay on for them.
  set(SVGEN_TEST_ENV_VULKAN ${SVGEN_TEST_ENV} "ASAN_OPTIONS=${SVGEN_ASAN_OPTIONS}:detect_leaks=0")
  list(APPEND SVGEN_TEST_ENV "ASAN_OPTIONS=${SVGEN_ASAN_OPTIONS}")
endif()
gtest_discover_tests(svgen_tests PROPERTIES ENVIRONMENT "${SVGEN_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# The sanitizer stage's subset (ctest -L sanitize): the CPU-heavy suites whole, and a few GPU and
# CLI tests on lavapipe (those matching SVGEN_VULKAN_TESTS get SVGEN_TEST_ENV_VULKAN). The label
# is set on the discovered tests by a script ctest runs after gtest_discover_tests' own.
set(SVGEN_SANITIZE_TESTS
  "^(AdjacencyWeld|AdjacencyEdges|AdjacencyContract|GenerationLayout|CpuGenerator|ReferenceGenerator[A-Za-z]*|MaskMetric|Raycast|LowLights/RaycastEdges|FillCuts|FillMap|ProceduralTest|ImageIo)[.]"
  "^(MeshImport[A-Za-z]*|SceneLoader|SceneLoaderHostile|SceneBudget|SceneRoundTrip|SceneFraming|SceneRealFiles|HostileInput)[.]"
  "^(GltfExtensions|GltfHostileStreams)[.]"
  "^GltfInstancing[.]BudgetCountsInstancesTimesTriangles$"
  "^GpuGenerator[.](ClosedMesh|OpenMesh|NonManifoldMesh|MixedPartModes)MatchesReference$"
  "^GpuGenerator[.]RenderRegeneratesAfterOverflowWithTheSameResult$"
  "^GpuRender[.](MasksMatchRayTracedReferenceOnClosedOpenAndNonManifoldScenes|ZFailSurvivesEyeInsideShadowVolumeWhereZPassInverts)$"
  "^Cli[.](RendersDefaultSceneWithMaskAndStats|BadInputGivesOneLineErrorAndStatus2)$"
  "^Api[.]"
  "^(AnimationChannels|Deform|AnimatedGltf)[.]"
  "^GpuAnimation[.]DeformKernelMatchesTheCpuPose$"
  "^CliAnimation[.]BadAnimationInputIsAUsageError$"
  "^(CliNumbers|CliOutputs|OutputFiles)[.]")
set(SVGEN_VULKAN_TESTS "^(Gpu[A-Za-z]*|Cli|CliAnimation|CliNumbers|CliOutputs|HostileInput|Api|GltfHostileStreams|GltfInstancing)[.]")
list(JOIN SVGEN_SANITIZE_TESTS "|" SVGEN_SANITIZE_REGEX)
configure_file(sanitize_labels.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sanitize_labels.cmake @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/sanitize_labels.cmake)

if(SVGEN_FUZZ)
  add_subdirectory(fuzz)
endif()

# The installed package: cmake --install into a scratch prefix, a find_package(svgen) consumer
# built against it and run.
add_test(NAME Package.InstallAndFindPackage
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package -DCXX=${CMAKE_CXX_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)

# samples/embed against the installed package: built with find_package(svgen) only, run on a few
# scenes (several lights included) next to `svgen render` with the same arguments; the masks must
# match (tests/embed/run.cmake; at most SVGEN_EMBED_MAX_DIFF differing pixels per mask).
set(SVGEN_EMBED_MAX_DIFF 0)
add_executable(svgen_mask_diff ${CMAKE_CURRENT_SOURCE_DIR}/embed/mask_diff.cpp)
target_link_libraries(svgen_mask_diff PRIVATE svgen_eval)
add_test(NAME Embed.MasksMatchSvgenRender
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/embed-test
          -DEMBED_DIR=${SVGEN_DIR}/samples/embed -DSOURCE_DIR=${SVGEN_DIR}
          -DSVGEN=$<TARGET_FILE:svgen_cli> -DMASK_DIFF=$<TARGET_FILE:svgen_mask_diff> -DMAX_DIFF=${SVGEN_EMBED_MAX_DIFF}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed/run.cmake)
set_tests_properties(Embed.MasksMatchSvgenRender PROPERTIES ENVIRONMENT "${SVGEN_TEST_ENV}" TIMEOUT 300)

# samples/hello, the minimal example, against the installed package: built with find_package(svgen)
# only, run with the validation layer; its mask must hold shadow, lit and background pixels.
add_test(NAME Hello.BuildsAgainstTheInstalledPackageAndDrawsAShadow
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/hello-test
          -DHELLO_DIR=${SVGEN_DIR}/samples/hello -P ${CMAKE_CURRENT_SOURCE_DIR}/hello/run.cmake)
set_tests_properties(Hello.BuildsAgainstTheInstalledPackageAndDrawsAShadow PROPERTIES
  ENVIRONMENT "${SVGEN_TEST_ENV};VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation" TIMEOUT 300)

# svgen taken in with add_subdirectory by a host project: svgen::svgen alone, the host's build
# type, none of svgen's CLI or tests, no Vulkan loader on the host's link line.
add_test(NAME Package.AddSubdirectory
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${SVGEN_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/subdirectory-test
          -DHOST_DIR=${CMAKE_CURRENT_SOURCE_DIR}/subdirectory -P ${CMAKE_CURRENT_SOURCE_DIR}/subdirectory/run.cmake)
set_tests_properties(Package.AddSubdirectory PROPERTIES TIMEOUT 900)

# The public API's frames in flight and per-frame allocations (tests/frames/): an executable of
# its own, as it replaces the global operator new and delete to count allocations.
add_executable(svgen_frames_tests ${CMAKE_CURRENT_SOURCE_DIR}/frames/frames_test.cpp ${PROJECT_SOURCE_DIR}/samples/embed/caller_device.cpp)
target_link_libraries(svgen_frames_tests PRIVATE svgen svgen_scene Vulkan::Vulkan GTest::gtest GTest::gtest_main)
target_compile_options(svgen_frames_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
set(SVGEN_FRAMES_TEST_ENV ${SVGEN_TEST_ENV})
if(SVGEN_SANITIZE)
  set(SVGEN_FRAMES_TEST_ENV ${SVGEN_TEST_ENV_VULKAN})  # a Vulkan device: no leak checks (see above)
endif()
gtest_discover_tests(svgen_frames_tests PROPERTIES ENVIRONMENT "${SVGEN_FRAMES_TEST_ENV}" DISCOVERY_TIMEOUT 60)
