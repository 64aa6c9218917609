# ctest driver: install the svgen build into a fresh prefix, configure and build the consumer
# against it, run it. -DBUILD_DIR (the svgen build), -DWORK_DIR (scratch), -DCONSUMER_DIR, -DCXX
# (the compiler, for counting the public header's includes).
include(${CMAKE_CURRENT_LIST_DIR}/../install_consumer.cmake)
build_against_install(${CONSUMER_DIR})
run(${WORK_DIR}/build/consumer)
message("${run_out}")

# The public header pulls in at most 3 svgen headers (its dependency list, as the compiler sees it).
set(prefix_include ${WORK_DIR}/prefix/include)
run(${CXX} -std=c++17 -MM -I${prefix_include} -x c++ ${prefix_include}/svgen/compute/svgen.h)
string(REGEX MATCHALL "svgen/[A-Za-z0-9_/]+\\.h" included "${run_out}")
list(REMOVE_DUPLICATES included)
list(REMOVE_ITEM included "svgen/compute/svgen.h")
list(LENGTH included count)
message("compute/svgen.h includes ${count} svgen header(s): ${included}")
if(count GREATER 3)
  message(FATAL_ERROR "compute/svgen.h pulls in ${count} svgen headers (at most 3): ${included}")
endif()
