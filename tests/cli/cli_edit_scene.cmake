# noc edit --scene end to end: the glyphs of a small pack pulled through a scene's frame towards a
# target frame of the same scene (the pack's own frame with a white outline: the text drawn
# bolder). The loss falls, the frame comes closer to the target, the time per feedback step is
# printed; texture mode writes the edited frame; bad input is one error line before any work.
#
#   cmake -DNOC=noc -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_edit_scene.cmake
foreach(v NOC FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_edit_scene.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error

set(pack "${OUT}/aeo.nocpack")
run_noc(bake "${FONT}" --chars aeo -o "${pack}" --iterations 300 --batch 4096 --no-error-report)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the bake failed\n${log}")
endif()
file(SHA256 "${pack}" pack_hash)
set(scene --instances 120 --width 400 --height 240 --min-size 16 --max-size 64 --seed 4)
run_noc(scene "${pack}" ${scene} --outline "1,#ffffff" -o "${OUT}/bold.png")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc scene failed\n${log}")
endif()

set(edited "${OUT}/edited.nocpack")
run_noc(edit "${pack}" --scene ${scene} --target "${OUT}/bold.png" -o "${edited}"
        --iterations 20 --rec-weight 0.1 --report "${OUT}/report.json")
if(NOT rc EQUAL 0 OR NOT EXISTS "${edited}")
  message(FATAL_ERROR "noc edit --scene failed\n${log}")
endif()
if(NOT out MATCHES "3 glyphs edited; loss ([0-9.e+-]+) -> ([0-9.e+-]+)")
  message(FATAL_ERROR "noc edit --scene printed no loss line\n${log}")
endif()
set(first ${CMAKE_MATCH_1})
set(last ${CMAKE_MATCH_2})
if(NOT out MATCHES "([0-9.]+) dB before, ([0-9.]+) dB after; [0-9.]+ s \\(([0-9.]+) ms a feedback step")
  message(FATAL_ERROR "noc edit --scene printed no PSNR and step-time line\n${log}")
endif()
set(printed_before ${CMAKE_MATCH_1})
set(printed_after ${CMAKE_MATCH_2})
# The PSNRs unrounded, from --report (the printed ones are these to two decimals).
json_number("${OUT}/report.json" before psnr_before)
json_number("${OUT}/report.json" after psnr_after)
json_number("${OUT}/report.json" glyphs glyphs)
if(NOT glyphs EQUAL 3)
  message(FATAL_ERROR "the report counts ${glyphs} glyphs edited, the scene draws 3")
endif()
foreach(which before after)
  to_micro("${${which}}" exact)
  to_micro("${printed_${which}}" shown)
  math(EXPR off "${exact} - ${shown}")
  if(off LESS -5000 OR off GREATER 5000)
    message(FATAL_ERROR "noc edit printed ${printed_${which}} dB ${which}, its report says "
                        "${${which}}")
  endif()
endforeach()
# The loss falls (LESS compares the printed numbers as floating point); the frame comes at least
# 3 dB closer to the target, compared unrounded. 3 dB: these 20 steps bring 4.96 dB on PoCL (the
# unit test asks 3 dB of its 40); the floor leaves two fifths of that for another device's float
# order, and an edit whose steps are too short or do not reach the glyphs falls below it.
if(NOT (last LESS first))
  message(FATAL_ERROR "the scene edit's loss did not fall: ${first} -> ${last}\n${log}")
endif()
to_micro("${before}" before_micro)
to_micro("${after}" after_micro)
math(EXPR gain "${after_micro} - ${before_micro}")
if(gain LESS 3000000)
  message(FATAL_ERROR "the scene edit brought the frame ${before} -> ${after} dB (want +3 dB)\n${log}")
endif()
message(STATUS "noc edit --scene: loss ${first} -> ${last}, frame ${before} -> ${after} dB")
run_noc(info "${edited}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "glyphs: 3")
  message(FATAL_ERROR "the edited pack does not read back with 3 glyphs\n${log}")
endif()

# Texture mode writes the edited frame at the scene's size.
run_noc(edit "${pack}" --scene ${scene} --target "${OUT}/bold.png" -o "${OUT}/frame.png"
        --mode texture --iterations 10)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/frame.png")
  message(FATAL_ERROR "noc edit --scene --mode texture failed\n${log}")
endif()

# Bad input: one line, nothing written, the input pack untouched.
expect_one_line_error(2 "invalid argument" "--char"
  edit "${pack}" --scene ${scene} --char a --target "${OUT}/bold.png" -o "${OUT}/c.nocpack")
expect_one_line_error(2 "invalid argument" "--instances"
  edit "${pack}" --char a --instances 10 --target "${OUT}/bold.png" -o "${OUT}/i.nocpack")
expect_one_line_error(2 "invalid argument" "--grid"
  edit "${pack}" --scene ${scene} --grid 128 --target "${OUT}/bold.png" -o "${OUT}/g.nocpack")
expect_one_line_error(1 "image error" "the scene 400x200"
  edit "${pack}" --scene --instances 120 --width 400 --height 200 --target "${OUT}/bold.png"
  -o "${OUT}/s.nocpack")
file(SHA256 "${pack}" pack_hash_after)
if(NOT pack_hash_after STREQUAL pack_hash)
  message(FATAL_ERROR "noc edit --scene changed the input pack")
endif()
foreach(f c.nocpack i.nocpack g.nocpack s.nocpack)
  if(EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "a refused noc edit wrote ${f}")
  endif()
endforeach()
message(STATUS "cli.edit_scene: all checks passed")
