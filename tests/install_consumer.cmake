# Shared by the ctest drivers that build a project against an installed svgen (package/run.cmake,
# embed/run.cmake, hello/run.cmake). run(COMMAND...) fails the test with the command's output unless
# it exits 0, and leaves its standard output in run_out and its standard error in run_err. build_against_install(SOURCE_DIR) starts from an empty
# WORK_DIR, installs BUILD_DIR into WORK_DIR/prefix and configures and builds SOURCE_DIR against it
# in WORK_DIR/build (find_package only).
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
  set(run_err "${err}" PARENT_SCOPE)
endfunction()

# Fails the test when the link line of TARGET, built in BUILD (a build folder), matches PATTERN;
# WHY says what that would mean.
function(forbid_in_link_line build target pattern why)
  file(READ ${build}/CMakeFiles/${target}.dir/link.txt link_line)
  if(link_line MATCHES "${pattern}")
    message(FATAL_ERROR "${target} ${why}: ${link_line}")
  endif()
endfunction()

function(build_against_install source_dir)
  file(REMOVE_RECURSE ${WORK_DIR})
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
  run(${CMAKE_COMMAND} -S ${source_dir} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
endfunction()
