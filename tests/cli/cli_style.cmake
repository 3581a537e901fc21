# Style graphs through the command line: a bake with a wider SDF range, noc render and noc scene
# with the example styles (per-instance styles in the scene), and bad style files refused with
# one message naming the file and node, leaving an existing output as it was.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(pack "${OUT}/wide.nocpack")
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars "Ag" -o "${pack}" --iterations 20
                        --batch 256 --spread 8 --margin 8
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake --spread 8 --margin 8 failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" info "${pack}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT out MATCHES "margin 8, spread 8 texels")
  message(FATAL_ERROR "the pack does not record its range: ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars "A" -o "${OUT}/no.nocpack" --spread 40
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--spread")
  message(FATAL_ERROR "a spread of 40 was not refused (${rc}): ${out}${err}")
endif()
foreach(style metal neon canvas)
  execute_process(COMMAND "${NOC}" render "${pack}" --text "Ag gA" --size 64
                          --style "${STYLES}/${style}.json" -o "${OUT}/${style}.png"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/${style}.png")
    message(FATAL_ERROR "noc render --style ${style}.json failed (${rc}): ${out}${err}")
  endif()
endforeach()
execute_process(COMMAND "${NOC}" scene --packs "${pack}" --instances 200 --width 320 --height 200
                        --style "${STYLES}/metal.json" --style "${STYLES}/neon.json"
                        -o "${OUT}/scene.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/scene.png")
  message(FATAL_ERROR "noc scene --style --style failed (${rc}): ${out}${err}")
endif()
# Bad style files: one message naming the file and the node; the existing image stays.
file(READ "${OUT}/metal.png" before HEX)
foreach(case "unknown_node.json;layer 1, node 2: unknown node type 'sparkle'"
             "wrong_type.json;layer 1, node 1 \\(outer_glow\\): 'radius' must be a number"
             "missing_image.json;layer 1, node 1 \\(image\\): cannot read image 'no-such-texture.png'")
  list(GET case 0 file)
  list(GET case 1 message)
  execute_process(COMMAND "${NOC}" render "${pack}" --text "Ag" --style "${BAD}/${file}"
                          -o "${OUT}/metal.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "${file}: ${message}")
    message(FATAL_ERROR "${file} was not refused clearly (${rc}): ${out}${err}")
  endif()
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines n)
  if(n GREATER 1)
    message(FATAL_ERROR "${file}: more than one line of error: ${err}")
  endif()
endforeach()
file(READ "${OUT}/metal.png" after HEX)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "a refused style changed the existing output")
endif()
execute_process(COMMAND "${NOC}" render "${pack}" --text "Ag" --style "${STYLES}/neon.json"
                        --glow 3 -o "${OUT}/x.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--style and --glow exclude each other")
  message(FATAL_ERROR "--style with --glow was not refused (${rc}): ${out}${err}")
endif()
