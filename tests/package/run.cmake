# ctest driver: install the svgen build into a fresh prefix, configure and build the consumer
# against it, run it. -DBUILD_DIR (the svgen build), -DWORK_DIR (scratch), -DCONSUMER_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/../install_consumer.cmake)
build_against_install(${CONSUMER_DIR})
run(${WORK_DIR}/build/consumer)
message("${run_out}")
