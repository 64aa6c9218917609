find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SVGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(svgen_tests ${SVGEN_TEST_SOURCES})
target_link_libraries(svgen_tests PRIVATE svgen_app GTest::gtest GTest::gtest_main)
target_compile_options(svgen_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_compile_definitions(svgen_tests PRIVATE
  SVGEN_CLI_PATH="$<TARGET_FILE:svgen_cli>" SVGEN_TEST_OUT="${PROJECT_BINARY_DIR}/test-out")
add_dependencies(svgen_tests svgen_cli)

# Lavapipe everywhere, validation on: GPU tests fail on any validation message.
set(SVGEN_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "MESA_VK_IGNORE_CONFORMANCE_WARNING=1"
  "SVGEN_VALIDATION=1"
  "LP_NUM_THREADS=2")
gtest_discover_tests(svgen_tests PROPERTIES ENVIRONMENT "${SVGEN_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# The installed package: cmake --install into a scratch prefix, a find_package(svgen) consumer
# built against it and run.
add_test(NAME Package.InstallAndFindPackage
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)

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
