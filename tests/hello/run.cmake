# ctest driver for samples/hello: install the svgen build into a fresh prefix, build the hello world
# against it (find_package(svgen) only), run it with the validation layer, and check that its mask
# holds the cube's shadow, lit ground and background, and that a failure is one error line.
#   -DBUILD_DIR (the svgen build) -DWORK_DIR (scratch) -DHELLO_DIR (samples/hello)
include(${CMAKE_CURRENT_LIST_DIR}/../install_consumer.cmake)
build_against_install(${HELLO_DIR})
set(HELLO ${WORK_DIR}/build/svgen_hello)

# svgen::svgen and the Vulkan loader only.
forbid_in_link_line(${WORK_DIR}/build svgen_hello "svgen_scene|svgen_view_flags|embree|OpenImageIO"
                    "links more than svgen::svgen and Vulkan")

run(${HELLO} ${WORK_DIR}/hello_mask.png)
if(run_out MATCHES "VUID-|Validation (Error|Warning)" OR run_err MATCHES "VUID-|Validation (Error|Warning)")
  message(FATAL_ERROR "svgen_hello: validation messages:\n${run_out}\n${run_err}")
endif()
if(NOT EXISTS ${WORK_DIR}/hello_mask.png)
  message(FATAL_ERROR "svgen_hello did not write hello_mask.png:\n${run_out}")
endif()
# 320 x 240: the cube's shadow on the ground (0), the lit ground and cube (255), the background (128).
if(NOT run_out MATCHES "shadowed=([0-9]+) lit=([0-9]+) empty=([0-9]+)"
   OR CMAKE_MATCH_1 LESS 1000 OR CMAKE_MATCH_2 LESS 10000 OR CMAKE_MATCH_3 LESS 1000)
  message(FATAL_ERROR "svgen_hello: expected a shadow, lit and background pixels: ${run_out}")
endif()

# A failure: non-zero exit and one error line.
execute_process(COMMAND ${HELLO} ${WORK_DIR}/no-such-dir/mask.png RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "^svgen_hello: error: [^\n]+\n$")
  message(FATAL_ERROR "svgen_hello with an unwritable mask: expected one error line and a non-zero exit, got ${rc}: ${err}")
endif()
message("${run_out}")
