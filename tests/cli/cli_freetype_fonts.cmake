# Fonts HarfBuzz reads through FreeType, end to end through the real `noc`. A PostScript Type 1
# font: baked (FreeType's outlines), its closure taken and its text rendered with the pack's
# embedded copy, with --font, and found beside a pack without one; its AFM metrics file is
# refused as not a font, in one line. A WOFF file (written by fontTools from a TrueType font):
# baked and rendered, kerned by the GPOS table FreeType unpacks.
#
#   cmake -DNOC=build/noc -DFONT=/usr/share/fonts/type1/urw-base35/C059-Roman.t1
#         -DPYTHON=python3 -DTTF=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_freetype_fonts.cmake
foreach(v NOC FONT PYTHON TTF OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_freetype_fonts.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # must, expect_one_line_error

set(pack "${OUT}/type1.nocpack")
must(bake "${FONT}" -o "${pack}" --closure "Type 1" --iterations 20 --batch 256 --no-error-report)
must(info "${pack}" --glyphs)
foreach(c 0054 0079 0070 0065 0031) # T y p e 1
  if(NOT out MATCHES "U\\+${c} glyph [1-9]")
    message(FATAL_ERROR "the closure of 'Type 1' lacks U+${c}:\n${out}")
  endif()
endforeach()
must(render "${pack}" --text "Type 1" -o "${OUT}/embedded.png")
must(render "${pack}" --text "Type 1" --font "${FONT}" -o "${OUT}/font.png")
foreach(png embedded font)
  file(READ "${OUT}/${png}.png" magic LIMIT 8 HEX)
  if(NOT magic STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${png}.png is not a PNG")
  endif()
endforeach()
file(SHA256 "${OUT}/embedded.png" a)
file(SHA256 "${OUT}/font.png" b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the embedded font and --font render differently")
endif()

# Without the embedded copy, the file named after the pack's font beside it is found.
get_filename_component(name "${FONT}" NAME)
file(MAKE_DIRECTORY "${OUT}/beside")
file(COPY "${FONT}" DESTINATION "${OUT}/beside")
must(bake "${OUT}/beside/${name}" -o "${OUT}/beside/bare.nocpack" --chars "Tye" --no-embed-font
     --iterations 20 --batch 256 --no-error-report)
must(render "${OUT}/beside/bare.nocpack" --text "Tye" -o "${OUT}/beside.png")

string(REGEX REPLACE "\\.(t1|pfb)$" ".afm" afm "${FONT}")
if(EXISTS "${afm}")
  expect_one_line_error(1 "not a font" "${afm}" bake "${afm}" -o "${OUT}/afm.nocpack" --chars A)
  if(EXISTS "${OUT}/afm.nocpack")
    message(FATAL_ERROR "a refused bake left an output")
  endif()
endif()

# WOFF: the same sfnt tables, compressed; HarfBuzz alone reads none of it.
set(woff "${OUT}/Arimo-Regular.woff")
execute_process(COMMAND "${PYTHON}" -c
  "import sys\nfrom fontTools.ttLib import TTFont\nf = TTFont(sys.argv[1])\nf.flavor = 'woff'\nf.save(sys.argv[2])"
  "${TTF}" "${woff}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fontTools could not write the WOFF file: ${err}")
endif()
must(bake "${woff}" -o "${OUT}/woff.nocpack" --chars "AVT" --iterations 20 --batch 256
     --no-error-report)
must(render "${OUT}/woff.nocpack" --text "AVT" -o "${OUT}/woff.png")
set(kerned "${out}")
must(render "${OUT}/woff.nocpack" --text "AVT" --features -kern -o "${OUT}/woff-plain.png")
string(REGEX MATCH "([0-9]+)x[0-9]+ ->" m "${kerned}")
set(kerned_width "${CMAKE_MATCH_1}")
string(REGEX MATCH "([0-9]+)x[0-9]+ ->" m "${out}")
if(NOT kerned_width OR NOT kerned_width LESS CMAKE_MATCH_1)
  message(FATAL_ERROR "the WOFF font's AVT is not kerned (${kerned_width} px, without kerning "
                      "${CMAKE_MATCH_1} px)")
endif()
message(STATUS "Type 1 and WOFF: baked, shaped and rendered")
