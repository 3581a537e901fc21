# Glyph sets through the real `noc` binary: --closure bakes the ligatures HarfBuzz produces
# (glyphs without a code point) and `noc render` draws them; --all-glyphs bakes every glyph of
# the font (fontTools' count is the reference); --glyphs takes indices; --charset reads
# msdf-atlas-gen's syntax; --skip-missing skips and lists unassigned code points, which
# without it are one error naming the character before any training.
#
#   cmake -DNOC=build/noc -DPYTHON=/usr/bin/python3 -DFONT_DIR=fonts -DOUT=scratch
#         -P cli_glyph_sets.cmake
foreach(v NOC PYTHON FONT_DIR OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_glyph_sets.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error
set(quick --iterations 5 --batch 256 --no-error-report)

# --- the closure of "ffi fl": EB Garamond's f_f_i and f_l ligatures --------------------------
set(garamond "${FONT_DIR}/EBGaramond-Regular.ttf")
execute_process(COMMAND "${PYTHON}" -c
  "from fontTools.ttLib import TTFont; t = TTFont('${garamond}'); print(t.getGlyphID('f_f_i'), t.getGlyphID('f_l'))"
  RESULT_VARIABLE r OUTPUT_VARIABLE ligatures OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "fontTools could not read ${garamond}")
endif()
separate_arguments(ligatures)
list(GET ligatures 0 ffi)
list(GET ligatures 1 fl)
set(lig "${OUT}/ligatures.nocpack")
run_noc(bake "${garamond}" --closure "ffi fl" --chars fil -o "${lig}" ${quick})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake --closure failed:\n${log}")
endif()
# f, i, l, then the closure's ffi, space and fl: the ligatures without a code point.
run_noc(info "${lig}" --glyphs)
if(NOT out MATCHES "glyphs: 6,"
   OR NOT out MATCHES "characters: fil\\[glyph ${ffi}\\] \\[glyph ${fl}\\]\n"
   OR NOT out MATCHES "\\(no code point\\) glyph ${ffi}:"
   OR NOT out MATCHES "\\(no code point\\) glyph ${fl}:")
  message(FATAL_ERROR "the closure pack lacks the ligatures ${ffi} and ${fl}:\n${log}")
endif()
run_noc(render "${lig}" --text "ffi fl" -o "${OUT}/liga.png")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/liga.png")
  message(FATAL_ERROR "noc render of the ligatures failed:\n${log}")
endif()
run_noc(render "${lig}" --text "ffi fl" --features=-liga -o "${OUT}/no-liga.png")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/no-liga.png")
  message(FATAL_ERROR "noc render without ligatures failed:\n${log}")
endif()
file(SIZE "${OUT}/liga.png" liga_size)
file(SHA256 "${OUT}/liga.png" a)
file(SHA256 "${OUT}/no-liga.png" b)
if(a STREQUAL b OR liga_size LESS 200)
  message(FATAL_ERROR "the ligature render is empty or the same as the one without ligatures")
endif()
# noc infer names the glyphs without a code point by their index: one file each.
run_noc(infer "${lig}" --out "${OUT}/inferred")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/inferred/ligatures/glyph-${ffi}.png"
   OR NOT EXISTS "${OUT}/inferred/ligatures/glyph-${fl}.png"
   OR NOT EXISTS "${OUT}/inferred/ligatures/U+0066.png")
  message(FATAL_ERROR "noc infer did not write the ligatures by glyph index:\n${log}")
endif()
# The ligatures alone: "ffi fl" renders; without ligatures f, i and l are missing.
run_noc(bake "${garamond}" --closure "ffi fl" -o "${OUT}/only.nocpack" ${quick})
run_noc(render "${OUT}/only.nocpack" --text "ffi fl" -o "${OUT}/only.png")
if(NOT rc EQUAL 0 OR NOT out MATCHES "3 glyphs")
  message(FATAL_ERROR "noc render of the ligature-only pack failed:\n${log}")
endif()
expect_one_line_error(1 "missing glyph" "has no glyph"
                      render "${OUT}/only.nocpack" --text "ffi fl" --features=-liga -o "${OUT}/x.png")

# --- every glyph: as many as the font has ----------------------------------------------------
set(creepster "${FONT_DIR}/Creepster-Regular.ttf")
execute_process(COMMAND "${PYTHON}" -c
  "from fontTools.ttLib import TTFont; print(TTFont('${creepster}')['maxp'].numGlyphs)"
  OUTPUT_VARIABLE count OUTPUT_STRIP_TRAILING_WHITESPACE)
run_noc(bake "${creepster}" --all-glyphs -o "${OUT}/all.nocpack" ${quick})
if(NOT rc EQUAL 0 OR NOT out MATCHES "training ${count} glyphs")
  message(FATAL_ERROR "noc bake --all-glyphs did not train ${count} glyphs:\n${log}")
endif()
run_noc(info "${OUT}/all.nocpack")
if(NOT out MATCHES "glyphs: ${count},")
  message(FATAL_ERROR "the --all-glyphs pack does not hold ${count} glyphs:\n${log}")
endif()

# --- glyph indices ----------------------------------------------------------------------------
run_noc(bake "${creepster}" --glyphs "3-10,20" -o "${OUT}/indices.nocpack" ${quick})
run_noc(info "${OUT}/indices.nocpack" --glyphs)
string(REGEX MATCHALL "glyph [0-9]+:" listed "${out}")
if(NOT listed STREQUAL "glyph 3:;glyph 4:;glyph 5:;glyph 6:;glyph 7:;glyph 8:;glyph 9:;glyph 10:;glyph 20:")
  message(FATAL_ERROR "noc bake --glyphs 3-10,20 baked other glyphs (${listed}):\n${log}")
endif()
expect_one_line_error(2 "invalid argument" "glyph index ${count} is out of range"
                      bake "${creepster}" --glyphs "${count}" -o "${OUT}/x.nocpack" ${quick})
expect_one_line_error(2 "invalid argument" "--glyphs: range '9-3' ends before it starts"
                      bake "${creepster}" --glyphs "9-3" -o "${OUT}/x.nocpack" ${quick})

# --- charsets in msdf-atlas-gen's syntax -------------------------------------------------------
set(arimo "${FONT_DIR}/Arimo-Regular.ttf")
file(WRITE "${OUT}/set.txt" "['A', 'C'], 0x61\n\"xy\" 48\n")
run_noc(bake "${arimo}" --charset "${OUT}/set.txt" -o "${OUT}/charset.nocpack" ${quick})
run_noc(info "${OUT}/charset.nocpack")
if(NOT rc EQUAL 0 OR NOT out MATCHES "characters: ABCaxy0\n")
  message(FATAL_ERROR "noc bake --charset baked other characters:\n${log}")
endif()
file(WRITE "${OUT}/bad.txt" "'A'\n'B' C\n")
expect_one_line_error(2 "invalid argument" "bad.txt:2:5: charset: unexpected character 'C'"
                      bake "${arimo}" --charset "${OUT}/bad.txt" -o "${OUT}/x.nocpack" ${quick})

# --- unassigned code points: skipped and listed, or one error before any training --------------
run_noc(bake "${arimo}" --chars "A-Cぁ-ぃ" --skip-missing -o "${OUT}/skip.nocpack" ${quick})
if(NOT rc EQUAL 0 OR NOT out MATCHES "skipped 3 characters Arimo-Regular lacks: U\\+3041-U\\+3043\n")
  message(FATAL_ERROR "noc bake --skip-missing did not list the skipped characters:\n${log}")
endif()
run_noc(info "${OUT}/skip.nocpack")
if(NOT out MATCHES "glyphs: 3," OR NOT out MATCHES "characters: ABC\n")
  message(FATAL_ERROR "the --skip-missing pack:\n${log}")
endif()
expect_one_line_error(1 "missing glyph" "the font has no glyph for U+3041"
                      bake "${arimo}" --chars "A-Cぁ-ぃ" -o "${OUT}/x.nocpack" ${quick})
run_noc(bake "${arimo}" --chars "A-Cぁ-ぃ" -o "${OUT}/x.nocpack" ${quick}) # nothing on stdout:
if(NOT rc EQUAL 1 OR NOT out STREQUAL "" OR EXISTS "${OUT}/x.nocpack")   # no device, no training
  message(FATAL_ERROR "a bake with a missing character started work or wrote a pack:\n${log}")
endif()
