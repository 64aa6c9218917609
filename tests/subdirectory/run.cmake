# ctest driver: configure and build tests/subdirectory (add_subdirectory of svgen's source) in a
# scratch dir, check that the host's link line has no Vulkan loader, run it.
#   -DSOURCE_DIR (svgen's source root) -DWORK_DIR (scratch) -DHOST_DIR (tests/subdirectory)
include(${CMAKE_CURRENT_LIST_DIR}/../install_consumer.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} -S ${HOST_DIR} -B ${WORK_DIR} -DSVGEN_SOURCE=${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR} --target host --parallel 2)
forbid_in_link_line(${WORK_DIR} host "libvulkan" "links the Vulkan loader through svgen::svgen")
run(${WORK_DIR}/host)
message("${run_out}")
