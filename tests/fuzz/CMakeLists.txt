# libFuzzer targets (SVGEN_FUZZ, clang only): one file per target, linking the libraries the CLI
# uses, which SVGEN_FUZZ builds with -fsanitize=fuzzer-no-link (plus ASan/UBSan with
# SVGEN_SANITIZE). Each target gets a bounded CTest run over its checked-in seed corpus
# (corpus/<target>/, read only: new inputs go to the build tree) with its dictionary
# (<target>.dict) where there is one; labels fuzz and sanitize.
set(SVGEN_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in its CTest test")

add_library(svgen_fuzz_common STATIC fuzz_input_file.cpp)
svgen_target_defaults(svgen_fuzz_common)
target_link_libraries(svgen_fuzz_common PUBLIC svgen_app)

set(SVGEN_FUZZ_WORK ${PROJECT_BINARY_DIR}/fuzz-work)
foreach(name gltf mesh_import adjacency meshopt draco)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  svgen_target_defaults(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE svgen_fuzz_common)
  file(MAKE_DIRECTORY ${SVGEN_FUZZ_WORK}/${name})
  set(dict)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_test(NAME Fuzz.${name}
    COMMAND fuzz_${name} -max_total_time=${SVGEN_FUZZ_SECONDS} -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 ${dict}
            -artifact_prefix=${SVGEN_FUZZ_WORK}/${name}- ${SVGEN_FUZZ_WORK}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS "fuzz;sanitize" ENVIRONMENT "${SVGEN_TEST_ENV}")
endforeach()
