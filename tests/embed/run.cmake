# ctest driver for samples/embed: install the svgen build into a fresh prefix, configure and build
# the example against it (find_package only), run it and `svgen render` with the same arguments on
# a few scenes, and hold the masks to at most MAX_DIFF differing pixels per mask; check --repeat and
# --stats (the JSON's frame_ms, a bad path refused before any mask is written).
#   -DBUILD_DIR (the svgen build) -DWORK_DIR (scratch) -DEMBED_DIR (samples/embed) -DSVGEN (the CLI)
#   -DMASK_DIFF (svgen_mask_diff) -DSOURCE_DIR (svgen's source root) -DMAX_DIFF
include(${CMAKE_CURRENT_LIST_DIR}/../install_consumer.cmake)
build_against_install(${EMBED_DIR})
set(EMBED ${WORK_DIR}/build/svgen_embed)

# What an embedding renderer never links.
forbid_in_link_line(${WORK_DIR}/build svgen_embed "embree|OpenImageIO" "links Embree or OpenImageIO")

# Bad input: a clear one-line error and exit 2, as svgen render.
foreach(bad "builtin:nope" "builtin:default;--light;sun:0,1,0" "builtin:default;--method;shadowmap" "${WORK_DIR}/missing.gltf"
            "builtin:default;--repeat;10001" "builtin:default;--repeat;-1" "builtin:default;--repeat;nan"
            "builtin:default;--fill-cuts;nope" "builtin:default;--fill-cuts;scissor,,box"
            # glTF extensions' paths: a hostile Draco stream, instances over the budget, a required
            # extension svgen lacks.
            "${SOURCE_DIR}/tests/data/hostile/draco_required.gltf" "${SOURCE_DIR}/tests/data/hostile/instanced_huge.gltf"
            "${SOURCE_DIR}/tests/data/hostile/lod_required.gltf")
  execute_process(COMMAND ${EMBED} ${bad} --mask ${WORK_DIR}/bad.png RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^svgen_embed: error: [^\n]+\n$")
    message(FATAL_ERROR "svgen_embed ${bad}: expected one error line and exit 2, got ${rc}: ${err}")
  endif()
endforeach()

# --stats: a path in a missing folder is refused before any work (exit 2, no mask written).
execute_process(COMMAND ${EMBED} builtin:default --width 64 --height 48 --mask ${WORK_DIR}/stats_bad.png
                        --stats ${WORK_DIR}/missing/stats.json
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "^svgen_embed: error: [^\n]+\n$" OR EXISTS ${WORK_DIR}/stats_bad.png)
  message(FATAL_ERROR "svgen_embed --stats in a missing folder: expected one error line, exit 2 and no mask, got ${rc}: ${err}")
endif()

# --repeat 2 --stats: the JSON holds frame_ms (the median of the two warm frames; null only where
# the queue has no timestamps), both warm frames' times and the run's facts.
run(${EMBED} builtin:default --width 160 --height 120 --repeat 2 --stats ${WORK_DIR}/stats.json --mask ${WORK_DIR}/stats.png)
if(NOT EXISTS ${WORK_DIR}/stats.json OR NOT EXISTS ${WORK_DIR}/stats.png)
  message(FATAL_ERROR "svgen_embed --repeat 2 --stats: wrote no stats.json or no mask")
endif()
file(READ ${WORK_DIR}/stats.json stats)
string(FIND "${stats}" "\"frame_ms\"" at)
if(at LESS 0)
  message(FATAL_ERROR "svgen_embed --stats: no frame_ms in ${stats}")
endif()
string(JSON frame_type TYPE "${stats}" frame_ms)
string(JSON warm LENGTH "${stats}" warm_frame_ms)
string(JSON repeat GET "${stats}" repeat)
string(JSON width GET "${stats}" width)
string(JSON light_count LENGTH "${stats}" lights)
if(NOT frame_type MATCHES "^(NUMBER|NULL)$" OR NOT warm EQUAL 2 OR NOT repeat EQUAL 2 OR NOT width EQUAL 160 OR NOT light_count EQUAL 1)
  message(FATAL_ERROR "svgen_embed --repeat 2 --stats: unexpected stats ${stats}")
endif()

# name|lights|arguments (space-separated; --mask is added)
set(cases
  "default|1|builtin:default --width 320 --height 240"
  "fin-gltf|1|'${SOURCE_DIR}/samples/scenes/fin.gltf' --width 256 --height 192 --method zpass"
  "fence-two-lights|2|builtin:fence --width 320 --height 180 --eye 0,2.5,9 --target 0,0.3,1 --light point:-3,3,-10 --light dir:0.3,-0.35,1 --method zfail")
if(EXISTS /usr/share/assimp/models/PLY/Wuson.ply)
  list(APPEND cases "wuson-ply|1|/usr/share/assimp/models/PLY/Wuson.ply --width 256 --height 192")
endif()
# Heavy enough for tile culling (121k triangles: auto culls from 50k), and the city bench scene.
set(engine /usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb)
if(EXISTS ${engine})
  list(APPEND cases "engine-tiles|1|${engine} --width 480 --height 270")
endif()
list(APPEND cases "city|1|builtin:city-400 --width 480 --height 270")
set(report "")
foreach(c ${cases})
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 name)
  list(GET parts 1 lights)
  list(GET parts 2 argline)
  separate_arguments(fields UNIX_COMMAND "${argline}")
  run(${EMBED} ${fields} --mask ${WORK_DIR}/${name}_embed.png)
  run(${SVGEN} render ${fields} --mask ${WORK_DIR}/${name}_render.png --out ${WORK_DIR}/${name}_color.png)
  set(masks ${name})
  if(lights GREATER 1)
    set(masks "")
    math(EXPR last "${lights} - 1")
    foreach(l RANGE ${last})
      list(APPEND masks ${name}_L${l})
    endforeach()
  endif()
  foreach(m ${masks})
    string(REGEX REPLACE "^${name}" "${name}_embed" a ${m})
    string(REGEX REPLACE "^${name}" "${name}_render" b ${m})
    if(NOT EXISTS ${WORK_DIR}/${a}.png)
      message(FATAL_ERROR "${name}: svgen_embed did not write ${a}.png (svgen render's naming)")
    endif()
    run(${MASK_DIFF} ${WORK_DIR}/${a}.png ${WORK_DIR}/${b}.png)
    string(STRIP "${run_out}" line)
    string(REGEX MATCH "differ=([0-9]+) .* geometry=([0-9]+) shadow=([0-9]+)" _ "${line}")
    set(differ ${CMAKE_MATCH_1})
    string(APPEND report "${m}: ${line}\n")
    if(CMAKE_MATCH_2 LESS 1000 OR CMAKE_MATCH_3 LESS 100)
      message(FATAL_ERROR "${m}: too little geometry or shadow to compare: ${line}")
    endif()
    if(differ GREATER MAX_DIFF)
      message(FATAL_ERROR "${m}: svgen_embed's mask and svgen render's differ in ${differ} pixels (at most ${MAX_DIFF}): ${line}\n${report}")
    endif()
  endforeach()
endforeach()
message("${report}")
