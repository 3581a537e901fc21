# noc render of several lines: a newline in --text (typed, or the escape \n) starts a line one
# line height below, the pack's recorded line height at the text's size rounded to whole pixels
# (read back from noc info --json); each line draws as its text alone does; and a character the
# pack lacks is named in the error, not only its glyph index.
#
#   cmake -DNOC=build/noc -DPYTHON=/usr/bin/python3 -DCHECK=tests/cli/check_lines.py
#         -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_text_lines.cmake
foreach(v NOC PYTHON CHECK FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_text_lines.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error

set(pack "${OUT}/ab.nocpack")
run_noc(bake "${FONT}" --chars ab -o "${pack}" --iterations 20 --batch 256 --no-error-report)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake failed:\n${log}")
endif()

# The line height in pixels at 48 px from the pack's own record.
run_noc(info "${pack}" --json)
file(WRITE "${OUT}/info.json" "${out}")
execute_process(COMMAND "${PYTHON}" -c
  "import json, sys; f = json.load(open(sys.argv[1]))['font']; print(round(f['line_height'] * 48 / f['units_per_em']))"
  "${OUT}/info.json" OUTPUT_VARIABLE line OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE r)
if(NOT r EQUAL 0 OR NOT line MATCHES "^[0-9]+$")
  message(FATAL_ERROR "no line height in noc info --json:\n${log}")
endif()

set(style --size 48 --color "#FFC040" --background "#203040")
function(render name text)
  run_noc(render "${pack}" --text "${text}" ${style} -o "${OUT}/${name}.png")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "noc render of '${text}' failed:\n${log}")
  endif()
endfunction()
render(ab "ab")
render(abba "abba")
render(two "ab\nabba")       # a newline typed in the argument
render(escaped "ab\\nabba")  # the two characters \ and n
render(three "ab\nabba\nab")
file(SHA256 "${OUT}/two.png" two)
file(SHA256 "${OUT}/escaped.png" escaped)
if(NOT two STREQUAL escaped)
  message(FATAL_ERROR "--text with \\n renders otherwise than with a newline")
endif()
foreach(check "two;ab;abba" "three;ab;abba;ab")
  list(POP_FRONT check multi)
  set(singles "")
  foreach(s ${check})
    list(APPEND singles "${OUT}/${s}.png")
  endforeach()
  execute_process(COMMAND "${PYTHON}" "${CHECK}" ${line} "${OUT}/${multi}.png" ${singles}
                  RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "the lines of ${multi}.png are not their own renders (${line} px apart):\n${o}${e}")
  endif()
  message(STATUS "${multi}: ${o}")
endforeach()

# A character the pack lacks, on the second line: named, with its code point and where it is.
expect_one_line_error(1 "missing glyph" "for 'c' (U+0063, byte 3 of the text)"
                      render "${pack}" --text "ab\nc" -o "${OUT}/missing.png")
if(EXISTS "${OUT}/missing.png")
  message(FATAL_ERROR "a refused render wrote an image")
endif()
