# noc bake -> info -> infer on a tiny run, and a corrupt pack's error.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(pack "${OUT}/tiny.nocpack")
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars "ab" -o "${pack}" --iterations 20 --batch 256
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${pack}")
  message(FATAL_ERROR "noc bake failed (${rc}): ${out}${err}")
endif()
if(NOT err MATCHES "iteration 20/20")
  message(FATAL_ERROR "no progress lines from noc bake: ${err}")
endif()
execute_process(COMMAND "${NOC}" info "${pack}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "glyphs: 2" OR NOT out MATCHES "characters: ab")
  message(FATAL_ERROR "noc info: ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" infer "${pack}" --out "${OUT}/inferred" --profile RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
# --profile: the device time per kernel name; infer runs batch-fused inference once for the pack.
if(NOT rc EQUAL 0 OR NOT err MATCHES "kernel time on"
   OR NOT err MATCHES "\nbfi_infer +1 +[0-9.]+ +[0-9.]+% +[0-9.]+\n"
   OR NOT err MATCHES "\n\\(all\\) +[0-9]+ +[0-9.]+ +100\\.0%")
  message(FATAL_ERROR "noc infer --profile printed no kernel table (${rc}): ${out}${err}")
endif()
# The folder is named after the pack file (tiny.nocpack), never after what the pack says.
set(stem tiny)
foreach(f U+0061.png U+0061.exr U+0062.png U+0062.exr)
  if(NOT EXISTS "${OUT}/inferred/${stem}/${f}")
    message(FATAL_ERROR "noc infer did not write ${f}: ${out}${err}")
  endif()
endforeach()
# A corrupt pack: one clear message, non-zero exit, and a re-bake onto it keeps working.
file(WRITE "${OUT}/corrupt.nocpack" "NOCPACK but not really a pack")
execute_process(COMMAND "${NOC}" info "${OUT}/corrupt.nocpack" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "corrupt.nocpack")
  message(FATAL_ERROR "a corrupt pack was not rejected clearly (${rc}): ${out}${err}")
endif()
# The real-time renderer on the tiny pack: text and a scene.
execute_process(COMMAND "${NOC}" render "${pack}" --text "ab ba" --size 48 --color "#FFCC00"
                        -o "${OUT}/text.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/text.png")
  message(FATAL_ERROR "noc render failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" scene --packs "${pack}" --instances 300 --width 320 --height 200
                        -o "${OUT}/scene.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/scene.png")
  message(FATAL_ERROR "noc scene failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" render "${pack}" --text "abc" -o "${OUT}/missing.png" --profile
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# (a command that fails prints its one error, no kernel table)
if(rc EQUAL 0 OR NOT err MATCHES "has no glyph" OR err MATCHES "kernel time")
  message(FATAL_ERROR "a character missing from the pack was not reported: ${out}${err}")
endif()
# The model's capacity per pack: stored in it, read back, inferred and rendered with it; a
# configuration the kernels cannot build is refused before any work.
set(small "${OUT}/small-model.nocpack")
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars ab -o "${small}" --iterations 20 --batch 256
                        --levels 6 --hidden 32 --log2-table-size 12 --no-error-report
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake --levels 6 --hidden 32 failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" info "${small}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT out MATCHES "grid 6 levels x 2 features" OR NOT out MATCHES "table 2\\^12"
   OR NOT out MATCHES "->32->32->1")
  message(FATAL_ERROR "the pack does not hold the configuration it was baked with: ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" render "${small}" --text "ab" -o "${OUT}/small.png"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/small.png")
  message(FATAL_ERROR "noc render of the small-model pack failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars ab -o "${OUT}/bad-model.nocpack" --hidden 20
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "multiple of 16" OR EXISTS "${OUT}/bad-model.nocpack")
  message(FATAL_ERROR "noc bake --hidden 20 was not refused as a bad argument (${rc}): ${out}${err}")
endif()
# --model auto keeps the default model for Latin text; --model with a capacity flag is refused.
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars ab -o "${OUT}/auto.nocpack" --iterations 5
                        --batch 256 --model auto --no-error-report
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "grid 4 levels")
  message(FATAL_ERROR "noc bake --model auto on Latin text (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars ab -o "${OUT}/auto2.nocpack" --model large
                        --hidden 32 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "leave out --hidden")
  message(FATAL_ERROR "noc bake --model large --hidden 32 was not refused (${rc}): ${out}${err}")
endif()
