# noc eval on a tiny bake: the files the evaluation promises (docs/design.md), a metrics.json
# with every promised field at its place and of its type, and a quality floor calibrated on
# what this bake scores, so a change that silently costs quality fails.
#
#   cmake -DNOC=noc -DFONT=fonts/EBGaramond-Regular.ttf -DFONT2=fonts/Arimo-Regular.ttf
#         -DOUT=scratch -P cli_eval.cmake
foreach(v NOC FONT FONT2 OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_eval.cmake needs -D${v}=...")
  endif()
endforeach()

# Cache-reference PSNR floors (dB). The bake is seeded and deterministic on a device; measured
# on PoCL (pthread, AMD EPYC, 2 cores), 30 iterations, batch 256, seed 1, five runs identical:
#   EBGaramond-Regular "No": U+004E 19.09, U+006F 19.14, mean 19.12 dB
#   Arimo-Regular "No":      U+004E 19.04, U+006F 18.99, mean 19.01 dB
# Each floor is 3 dB below its measurement (per glyph: below the lower glyph). For scale: on
# EBGaramond 1 iteration scores 6.6 dB, 5 iterations 10.9 dB and 100 iterations 30.9 dB, so the
# old floor of 10 dB let a bake pass that trained a sixth as far.
set(floor_garamond 16.1)
set(floor_garamond_glyph 16.0)
set(floor_arimo 16.0)
set(floor_arimo_glyph 15.9)

# json_get(OUT TYPE PATH...): the value at PATH of ${json}, which must be of TYPE (NUMBER,
# STRING, OBJECT, ARRAY; a NUMBER is also checked to read as one).
function(json_get out type)
  string(REPLACE ";" " " where "${ARGN}")
  string(JSON t ERROR_VARIABLE e TYPE "${json}" ${ARGN})
  if(e)
    message(FATAL_ERROR "metrics.json has no ${where}: ${e}")
  endif()
  if(NOT t STREQUAL type)
    message(FATAL_ERROR "metrics.json: ${where} is ${t}, expected ${type}")
  endif()
  string(JSON v GET "${json}" ${ARGN})
  if(type STREQUAL "NUMBER" AND NOT v MATCHES "^-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?$")
    message(FATAL_ERROR "metrics.json: ${where} = '${v}' is not a number")
  endif()
  set(${out} "${v}" PARENT_SCOPE)
endfunction()

# check_scores(PSNR_FLOOR PATH...): PATH holds psnr, ssim and rmse, all numbers; the PSNR at
# least PSNR_FLOOR ("" for none) and below the 100 dB given to identical images, SSIM in (0, 1],
# RMSE in (0, 1). Sets psnr in the caller.
function(check_scores floor)
  string(REPLACE ";" " " where "${ARGN}")
  json_get(p NUMBER ${ARGN} psnr)
  json_get(s NUMBER ${ARGN} ssim)
  json_get(r NUMBER ${ARGN} rmse)
  if(NOT floor STREQUAL "" AND p LESS floor)
    message(FATAL_ERROR "metrics.json: ${where}: PSNR ${p} dB is below the floor of ${floor} dB")
  endif()
  if(NOT p LESS 99 OR NOT s GREATER 0 OR s GREATER 1 OR NOT r GREATER 0 OR NOT r LESS 1)
    message(FATAL_ERROR "metrics.json: ${where}: implausible scores: PSNR ${p}, SSIM ${s}, RMSE ${r}")
  endif()
  set(psnr "${p}" PARENT_SCOPE)
endfunction()

# check_metrics(FONTS GLYPH_FLOORS FONT_FLOORS CHARS): the whole of ${json} for FONTS (stems, in
# evaluation order) each evaluated on CHARS (code points), with a cache-PSNR floor per glyph and
# per font mean (lists parallel to FONTS). Sets font_psnr_<stem> in the caller.
function(check_metrics fonts glyph_floors font_floors chars)
  json_get(device STRING device)
  if(device STREQUAL "")
    message(FATAL_ERROR "metrics.json: the device is empty")
  endif()
  json_get(v NUMBER settings infer_size)
  json_get(r NUMBER settings render_size)
  json_get(t NUMBER settings texture_size)
  if(NOT v EQUAL 64 OR NOT r EQUAL 512 OR NOT t EQUAL 64)
    message(FATAL_ERROR "metrics.json: settings ${v}/${r}/${t}, expected infer 64, render 512, "
                        "texture 64")
  endif()
  json_get(v STRING settings backend)
  json_get(v STRING settings model)
  json_get(v OBJECT settings packs)
  list(LENGTH fonts nf)
  list(LENGTH chars nc)
  math(EXPR want "${nf} * ${nc}")
  json_get(v ARRAY glyphs)
  string(JSON n LENGTH "${json}" glyphs)
  if(NOT n EQUAL want)
    message(FATAL_ERROR "metrics.json: ${n} glyphs, expected ${want}")
  endif()
  set(i 0)
  math(EXPR last_font "${nf} - 1")
  foreach(k RANGE ${last_font})
    list(GET fonts ${k} stem)
    list(GET glyph_floors ${k} gfloor)
    list(GET font_floors ${k} ffloor)
    json_get(it NUMBER settings packs ${stem} training iterations)
    json_get(b NUMBER settings packs ${stem} training batch)
    if(NOT it EQUAL 30 OR NOT b EQUAL 256)
      message(FATAL_ERROR "metrics.json: the pack of ${stem} trained ${it} x ${b}, expected 30 x 256")
    endif()
    set(lo "")
    set(hi "")
    foreach(cp ${chars})
      json_get(f STRING glyphs ${i} font)
      json_get(c NUMBER glyphs ${i} codepoint)
      if(NOT f STREQUAL stem OR NOT c EQUAL cp)
        message(FATAL_ERROR "metrics.json: glyph ${i} is ${c} of ${f}, expected ${cp} of ${stem}")
      endif()
      check_scores("${gfloor}" glyphs ${i} cache)
      if(lo STREQUAL "" OR psnr LESS lo)
        set(lo ${psnr})
      endif()
      if(hi STREQUAL "" OR psnr GREATER hi)
        set(hi ${psnr})
      endif()
      check_scores("" glyphs ${i} vector)
      math(EXPR i "${i} + 1")
    endforeach()
    # The font's mean lies between its glyphs' scores.
    check_scores("${ffloor}" fonts ${stem} cache)
    if(psnr LESS lo OR psnr GREATER hi)
      message(FATAL_ERROR "metrics.json: ${stem}'s mean PSNR ${psnr} is outside its glyphs' "
                          "${lo}..${hi}")
    endif()
    set(font_psnr_${stem} ${psnr} PARENT_SCOPE)
    if(k EQUAL 0 OR psnr LESS font_lo)
      set(font_lo ${psnr})
    endif()
    if(k EQUAL 0 OR psnr GREATER font_hi)
      set(font_hi ${psnr})
    endif()
    check_scores("" fonts ${stem} vector)
  endforeach()
  string(JSON n LENGTH "${json}" fonts)
  if(NOT n EQUAL nf)
    message(FATAL_ERROR "metrics.json: ${n} fonts, expected ${nf}")
  endif()
  # The overall mean (over all glyphs) lies between the fonts' means.
  check_scores("" overall cache)
  if(psnr LESS font_lo OR psnr GREATER font_hi)
    message(FATAL_ERROR "metrics.json: the overall PSNR ${psnr} is outside the fonts' "
                        "${font_lo}..${font_hi}")
  endif()
  check_scores("" overall vector)
  check_scores("" cache_reference_vs_vector)
endfunction()

# --- one font, baked by noc eval ----------------------------------------------------------------
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${NOC}" eval --fonts "${FONT}" --chars "No" --iterations 30 --batch 256
                        --out "${OUT}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc eval failed (${rc}): ${out}${err}")
endif()
get_filename_component(stem "${FONT}" NAME_WE)
foreach(f ${stem}/U+004E.png ${stem}/U+004E.residual.png ${stem}/U+006F.png
          ${stem}/U+006F.residual.png metrics.json figure3.png)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "noc eval did not write ${f}")
  endif()
endforeach()
file(READ "${OUT}/metrics.json" json)
check_metrics("${stem}" "${floor_garamond_glyph}" "${floor_garamond}" "78;111")
set(one_font_psnr ${font_psnr_${stem}})
json_get(overall NUMBER overall cache psnr)
if(NOT overall STREQUAL one_font_psnr)
  message(FATAL_ERROR "metrics.json: one font, yet overall PSNR ${overall} != the font's ${one_font_psnr}")
endif()
if(NOT out MATCHES "\\| Overall \\|")
  message(FATAL_ERROR "no Table-1 layout in the output: ${out}")
endif()
message(STATUS "${stem} No, 30 iterations: cache PSNR ${one_font_psnr} dB (floor ${floor_garamond})")

# --- several fonts and packs after one --fonts and one --packs (shell globs), in any order ------
get_filename_component(stem2 "${FONT2}" NAME_WE)
foreach(pair "${FONT}|${OUT}/a.nocpack" "${FONT2}|${OUT}/b.nocpack")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 f)
  list(GET pair 1 p)
  execute_process(COMMAND "${NOC}" bake "${f}" --chars "No" --iterations 30 --batch 256 -o "${p}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "noc bake failed (${rc}): ${out}${err}")
  endif()
endforeach()
execute_process(COMMAND "${NOC}" eval --fonts "${FONT}" "${FONT2}" --packs "${OUT}/b.nocpack"
                        "${OUT}/a.nocpack" --chars "No" --out "${OUT}/two"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc eval with two packs failed (${rc}): ${out}${err}")
endif()
file(READ "${OUT}/two/metrics.json" json)
check_metrics("${stem};${stem2}" "${floor_garamond_glyph};${floor_arimo_glyph}"
              "${floor_garamond};${floor_arimo}" "78;111")
# noc bake trains as noc eval's own bake does (same seed and settings): the same scores.
if(NOT font_psnr_${stem} STREQUAL one_font_psnr)
  message(FATAL_ERROR "the pack from noc bake scores ${font_psnr_${stem}} dB, noc eval's own "
                      "bake ${one_font_psnr} dB")
endif()
message(STATUS "${stem2} No, 30 iterations: cache PSNR ${font_psnr_${stem2}} dB (floor ${floor_arimo})")
