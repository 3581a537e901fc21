# The command line's contract through the real `noc` binary: every error is exactly one line
# "noc <command>: error (<kind>): <message>" on stderr with exit code 1 (2 for bad arguments),
# `noc --help` and `noc <command> --help` print the usage and exit 0, `noc --version` the
# version, `noc info --glyphs` prints a line per glyph, and a
# kernel that does not build is reported with its build log.
#
#   cmake -DNOC=build/noc -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_contract.cmake
foreach(v NOC FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_contract.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error


# no_files(DIR): nothing but folders under DIR (a failed command leaves no file behind).
function(no_files dir)
  file(GLOB_RECURSE left LIST_DIRECTORIES false "${dir}/*")
  file(GLOB_RECURSE hidden LIST_DIRECTORIES false "${dir}/.*")
  list(APPEND left ${hidden})
  if(left)
    message(FATAL_ERROR "a failed command left files behind: ${left}")
  endif()
endfunction()

# --- the one-line error form --------------------------------------------------------------------
expect_one_line_error(1 "file not found" "no-such-font.ttf"
                      sdf "${OUT}/no-such-font.ttf" --chars A --out "${OUT}/missing-font")
no_files("${OUT}/missing-font")
# A glyph the font lacks: exit code 1, and the message names the character.
expect_one_line_error(1 "missing glyph" "U+3041" sdf "${FONT}" --chars "Aぁ" --out "${OUT}/missing-glyph")
no_files("${OUT}/missing-glyph")
expect_one_line_error(2 "invalid argument" "--batch"
                      bake "${FONT}" --chars a --batch abc -o "${OUT}/bad-batch/p.nocpack")
no_files("${OUT}/bad-batch")

# A tiny pack for the commands that read one.
set(pack "${OUT}/tiny.nocpack")
run_noc(bake "${FONT}" --chars ab -o "${pack}" --iterations 20 --batch 256 --no-error-report)
if(NOT rc EQUAL 0 OR NOT EXISTS "${pack}")
  message(FATAL_ERROR "noc bake failed:\n${log}")
endif()
expect_one_line_error(2 "invalid argument" "--text" render "${pack}" -o "${OUT}/no-text/x.png")
no_files("${OUT}/no-text")

# --- noc info --glyphs: one line per glyph, in the pack's order -----------------------------------
run_noc(info "${pack}" --glyphs)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc info --glyphs failed:\n${log}")
endif()
string(REGEX MATCHALL "\n  U\\+00[0-9A-F][0-9A-F] glyph [0-9]+: advance " glyph_lines "${out}")
list(LENGTH glyph_lines n)
string(FIND "${out}" " U+0061 glyph " at_a)
string(FIND "${out}" " U+0062 glyph " at_b)
if(NOT n EQUAL 2 OR at_a EQUAL -1 OR at_b LESS at_a)
  message(FATAL_ERROR "expected one line per glyph (U+0061, then U+0062):\n${log}")
endif()
run_noc(info "${pack}")
string(FIND "${out}" " glyph " at)
if(NOT rc EQUAL 0 OR NOT at EQUAL -1)
  message(FATAL_ERROR "noc info without --glyphs printed glyph lines:\n${log}")
endif()

# --- help -------------------------------------------------------------------------------------
run_noc(--help)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^usage: noc ")
  message(FATAL_ERROR "noc --help should print the usage on stdout and exit 0:\n${log}")
endif()
# Every command answers --help (or -h, anywhere after it) with its own usage and exit 0, before
# it reads anything; the usage names every form of the command.
foreach(cmd devices sdf bake info infer eval render scene edit atlas)
  run_noc(${cmd} --help)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^usage: noc ${cmd}")
    message(FATAL_ERROR "noc ${cmd} --help should print its usage and exit 0:\n${log}")
  endif()
endforeach()
run_noc(bake "${OUT}/no-such-font.ttf" -o "${OUT}/x.nocpack" -h)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--all-glyphs" OR EXISTS "${OUT}/x.nocpack")
  message(FATAL_ERROR "noc bake ... -h should print the usage before any work:\n${log}")
endif()
run_noc(edit --help)
if(NOT out MATCHES "--glyph INDEX" OR NOT out MATCHES "--scene")
  message(FATAL_ERROR "noc edit --help lacks a form:\n${log}")
endif()
# An image output is written in the format its name says, or refused before any work.
expect_one_line_error(2 "invalid argument" "x.jpg"
                      scene "${pack}" --instances 3 -o "${OUT}/x.jpg")
if(EXISTS "${OUT}/x.jpg")
  message(FATAL_ERROR "noc scene -o x.jpg wrote a file")
endif()
run_noc(--version)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^noc [0-9]+\\.[0-9]+\\.[0-9]+\n$")
  message(FATAL_ERROR "noc --version should print the version:\n${log}")
endif()

# --- a kernel that does not build ---------------------------------------------------------------
# NOC_CL_BUILD_OPTIONS is appended to every program's build options; -Dfloat=( turns every
# `float` into a syntax error, so the first build fails (-DBROKEN=( would not: the kernels never
# use BROKEN). The message holds the build log, so it spans several lines, and the OpenCL
# compiler may print its own summary before it.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "NOC_CL_BUILD_OPTIONS=-Dfloat=("
                        "${NOC}" sdf "${FONT}" --chars a --out "${OUT}/kernel-build"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
set(log "NOC_CL_BUILD_OPTIONS=-Dfloat=( noc sdf\n--- exit: ${rc}\n--- stdout:\n${out}\n--- stderr:\n${err}")
string(FIND "${err}" "build log" at_log)
if(NOT rc EQUAL 1 OR NOT err MATCHES "(^|\n)noc sdf: error \\(kernel build failed\\): [^\n]*CL_BUILD_PROGRAM_FAILURE"
   OR at_log EQUAL -1)
  message(FATAL_ERROR "a kernel build failure should exit 1 with its build log:\n${log}")
endif()
no_files("${OUT}/kernel-build")
