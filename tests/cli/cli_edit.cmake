# noc edit end to end: a glyph of a small pack emboldened to a target made from its exact signed
# distance (make_edit_target); the edited pack scores what the edit reported when `noc eval
# --infer-size 512` renders it (image_psnr); texture mode writes a render; bad input is one
# error line before any work, and never touches the input pack.
#
#   cmake -DNOC=noc -DMAKE_TARGET=make_edit_target -DPSNR=image_psnr -DFONT=fonts/Arimo-Regular.ttf
#         -DOUT=scratch -P cli_edit.cmake
foreach(v NOC MAKE_TARGET PSNR FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_edit.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error

set(pack "${OUT}/ol.nocpack")
run_noc(bake "${FONT}" --chars ol -o "${pack}" --iterations 300 --batch 4096 --no-error-report)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the bake failed\n${log}")
endif()
file(SHA256 "${pack}" pack_hash)
execute_process(COMMAND "${MAKE_TARGET}" "${FONT}" o bold:0.5 "${OUT}/bold.png" RESULT_VARIABLE r
                OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "make_edit_target failed: ${o}${e}")
endif()

# The edit: PSNR before and after, printed; the pack written.
set(edited "${OUT}/edited.nocpack")
run_noc(edit "${pack}" --char o --target "${OUT}/bold.png" -o "${edited}" --iterations 60
        --report "${OUT}/report.json")
if(NOT rc EQUAL 0 OR NOT EXISTS "${edited}")
  message(FATAL_ERROR "noc edit failed\n${log}")
endif()
if(NOT out MATCHES "PSNR against the target: ([0-9.]+) dB before, ([0-9.]+) dB after")
  message(FATAL_ERROR "noc edit printed no PSNR line\n${log}")
endif()
set(before ${CMAKE_MATCH_1})
set(after ${CMAKE_MATCH_2})
if(NOT before LESS 25 OR NOT after GREATER 35)
  message(FATAL_ERROR "noc edit: ${before} dB -> ${after} dB (want < 25 before, > 35 after)\n${log}")
endif()
# The report holds the same PSNRs unrounded (within the printed half-hundredth), and the gain,
# compared unrounded, is at least 10 dB: the edit brings 26 here (14.9 -> 40.9 on PoCL); an edit
# whose steps do not reach the model brings none.
json_number("${OUT}/report.json" exact_before psnr_before)
json_number("${OUT}/report.json" exact_after psnr_after)
to_micro("${exact_before}" b_exact)
to_micro("${exact_after}" a_exact)
to_micro("${before}" b_shown)
to_micro("${after}" a_shown)
math(EXPR off_before "${b_exact} - ${b_shown}")
math(EXPR off_after "${a_exact} - ${a_shown}")
math(EXPR gain "${a_exact} - ${b_exact}")
if(off_before LESS -5000 OR off_before GREATER 5000 OR off_after LESS -5000 OR off_after GREATER 5000)
  message(FATAL_ERROR "noc edit printed ${before} -> ${after} dB, its report says "
                      "${exact_before} -> ${exact_after}")
endif()
if(gain LESS 10000000)
  message(FATAL_ERROR "noc edit gained ${exact_before} -> ${exact_after} dB (want +10 dB)")
endif()
message(STATUS "noc edit: ${before} dB -> ${after} dB")
run_noc(info "${edited}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "glyphs: 2")
  message(FATAL_ERROR "the edited pack does not read back with 2 glyphs\n${log}")
endif()

# noc eval renders the edited glyph as the edit scored it.
run_noc(eval --fonts "${FONT}" --packs "${edited}" --chars o --infer-size 512 --out "${OUT}/eval")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc eval of the edited pack failed\n${log}")
endif()
get_filename_component(stem "${FONT}" NAME_WE)
execute_process(COMMAND "${PSNR}" "${OUT}/eval/${stem}/U+006F.png" "${OUT}/bold.png"
                RESULT_VARIABLE r OUTPUT_VARIABLE scored ERROR_VARIABLE e)
string(STRIP "${scored}" scored)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "image_psnr failed: ${e}")
endif()
# Both print two decimals: compare in hundredths of a dB (the eval's PNG is 16-bit).
string(REPLACE "." "" scored_x100 "${scored}")
string(REPLACE "." "" after_x100 "${after}")
math(EXPR gap "${scored_x100} - ${after_x100}")
if(gap LESS -10 OR gap GREATER 10)
  message(FATAL_ERROR "noc eval's render of the edited glyph scores ${scored} dB against the "
                      "target, the edit reported ${after}")
endif()
message(STATUS "noc eval --infer-size 512 of the edited glyph: ${scored} dB against the target")

# The anchor on the pack's own grid: the edit also fits the model at the pack's 64 texel centres,
# because a texture inferred at the pack's size and magnified (noc eval without --infer-size,
# noc render) shows errors the 512 grid does not. The same edit without it scores lower there:
# 28.8 dB with the anchor, 26.7 without on PoCL; 1 dB of that difference is required (a pack-size
# render of the edit that the anchor does not reach is the anchorless one).
run_noc(edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/unanchored.nocpack"
        --iterations 60 --anchor-weight 0)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc edit --anchor-weight 0 failed\n${log}")
endif()
foreach(p edited unanchored)
  run_noc(eval --fonts "${FONT}" --packs "${OUT}/${p}.nocpack" --chars o --out "${OUT}/eval64-${p}")
  execute_process(COMMAND "${PSNR}" "${OUT}/eval64-${p}/${stem}/U+006F.png" "${OUT}/bold.png"
                  RESULT_VARIABLE r OUTPUT_VARIABLE at64_${p} ERROR_VARIABLE e)
  string(STRIP "${at64_${p}}" at64_${p})
  if(NOT rc EQUAL 0 OR NOT r EQUAL 0)
    message(FATAL_ERROR "noc eval at the pack's size or image_psnr failed: ${e}\n${log}")
  endif()
endforeach()
to_micro("${at64_edited}" anchored)
to_micro("${at64_unanchored}" unanchored)
math(EXPR anchor_gain "${anchored} - ${unanchored}")
if(anchor_gain LESS 1000000)
  message(FATAL_ERROR "at the pack's size the edited glyph scores ${at64_edited} dB with the "
                      "anchor, ${at64_unanchored} dB without (want 1 dB more with it)")
endif()
message(STATUS "at the pack's size: ${at64_edited} dB with the anchor, ${at64_unanchored} without")

# Texture mode: the texels only; a render is written, the pack stays as it was.
run_noc(edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/texture.png"
        --mode texture --iterations 40)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/texture.png")
  message(FATAL_ERROR "noc edit --mode texture failed\n${log}")
endif()

# The same glyph chosen by its glyph index (how a ligature without a character is edited)
# gives the same render.
run_noc(info "${pack}" --glyphs)
string(REGEX MATCH "U\\+006F glyph ([0-9]+):" _ "${out}")
set(o_index "${CMAKE_MATCH_1}")
run_noc(edit "${pack}" --glyph "${o_index}" --target "${OUT}/bold.png" -o "${OUT}/texture-gid.png"
        --mode texture --iterations 40)
file(SHA256 "${OUT}/texture.png" by_char)
file(SHA256 "${OUT}/texture-gid.png" by_index)
if(NOT rc EQUAL 0 OR "${o_index}" STREQUAL "" OR NOT by_char STREQUAL by_index)
  message(FATAL_ERROR "noc edit --glyph ${o_index} is not noc edit --char o\n${log}")
endif()

# Bad input: one line, the right kind, nothing written.
expect_one_line_error(1 "missing glyph" "the pack has no glyph 65000"
  edit "${pack}" --glyph 65000 --target "${OUT}/bold.png" -o "${OUT}/g.nocpack")
expect_one_line_error(2 "invalid argument" "--char C or --glyph INDEX"
  edit "${pack}" --char o --glyph 3 --target "${OUT}/bold.png" -o "${OUT}/g.nocpack")
expect_one_line_error(1 "missing glyph" "U+005A"
  edit "${pack}" --char Z --target "${OUT}/bold.png" -o "${OUT}/z.nocpack")
expect_one_line_error(2 "invalid argument" "--mode"
  edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/m.nocpack" --mode pixels)
expect_one_line_error(2 "invalid argument" "--char"
  edit "${pack}" --char ol --target "${OUT}/bold.png" -o "${OUT}/c.nocpack")
expect_one_line_error(2 "invalid argument" "--iterations"
  edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/i.nocpack" --iterations 0)
expect_one_line_error(1 "image error" "no-such.png"
  edit "${pack}" --char o --target "${OUT}/no-such.png" -o "${OUT}/t.nocpack")
# A target of the wrong size (a 100-pixel render of noc sdf) and an RGBA one (noc render).
run_noc(sdf "${FONT}" --chars o --out "${OUT}/sdf" --render 100)
file(GLOB small "${OUT}/sdf/*/U+006F.render.png" "${OUT}/sdf/*/*render*.png")
list(LENGTH small n_small)
if(n_small GREATER 0)
  list(GET small 0 small)
  expect_one_line_error(1 "image error" "100x100"
    edit "${pack}" --char o --target "${small}" -o "${OUT}/s.nocpack")
endif()
run_noc(render "${pack}" --font "${FONT}" --text o -o "${OUT}/rgba.png")
expect_one_line_error(1 "image error" "channels"
  edit "${pack}" --char o --target "${OUT}/rgba.png" -o "${OUT}/r.nocpack")
expect_one_line_error(2 "invalid argument" "-o OUT.png"
  edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/tx.nocpack" --mode texture)
expect_one_line_error(2 "invalid argument" "OUT.nocpack"
  edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/cx.png")
# The output may not be the input; the input pack is untouched by all of the above.
expect_one_line_error(1 "I/O error" ""
  edit "${pack}" --char o --target "${OUT}/bold.png" -o "${pack}")
expect_one_line_error(1 "I/O error" "--report"
  edit "${pack}" --char o --target "${OUT}/bold.png" -o "${OUT}/rp.nocpack" --report "${pack}")
expect_one_line_error(1 "missing glyph" "U+005A"
  edit "${pack}" --char Z --target "${OUT}/bold.png" -o "${OUT}/z.nocpack"
  --report "${OUT}/z.json")
file(SHA256 "${pack}" pack_hash_after)
if(NOT pack_hash_after STREQUAL pack_hash)
  message(FATAL_ERROR "a refused noc edit changed the input pack")
endif()
foreach(f z.nocpack m.nocpack c.nocpack i.nocpack t.nocpack s.nocpack r.nocpack tx.nocpack cx.png
        rp.nocpack z.json)
  if(EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "a refused noc edit wrote ${f}")
  endif()
endforeach()
message(STATUS "cli.edit: all checks passed")
