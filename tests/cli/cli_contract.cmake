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

# --- the conventions every command shares -------------------------------------------------------
# Numbers are typed and range-checked, floats included, and the message names the option.
expect_one_line_error(2 "invalid argument" "--lr: expects a number, got 'abc'"
                      bake "${FONT}" --chars a --lr abc -o "${OUT}/lr/p.nocpack")
expect_one_line_error(2 "invalid argument" "--lr: must be in"
                      bake "${FONT}" --chars a --lr -1 -o "${OUT}/lr/p.nocpack")
expect_one_line_error(2 "invalid argument" "--lr" edit "${pack}" --char a --lr 11
                      --target "${OUT}/t.png" -o "${OUT}/lr/e.nocpack")
expect_one_line_error(2 "invalid argument" "--size: must be in 1..4096"
                      render "${pack}" --text a --size 0 -o "${OUT}/lr/x.png")
no_files("${OUT}/lr")
# A mistyped option is named with the one meant; so is a mistyped command.
expect_one_line_error(2 "invalid argument" "unknown option --iteratons (did you mean --iterations?)"
                      bake "${FONT}" --iteratons 5 -o "${OUT}/typo.nocpack")
expect_one_line_error(2 "invalid argument" "unknown option --txt (did you mean --text?)"
                      render "${pack}" --txt a -o "${OUT}/typo.png")
run_noc(rendr "${pack}")
if(NOT rc EQUAL 2 OR NOT err STREQUAL
   "noc: error (invalid argument): unknown command 'rendr' (did you mean 'render'?); noc --help lists the commands\n")
  message(FATAL_ERROR "a mistyped command should be named with the one meant:\n${log}")
endif()
# One prefix, never doubled: the message itself does not repeat "noc <command>:".
foreach(args "bake;${FONT};--chars;a"  "render;${pack};-o;${OUT}/p.png"  "sdf;${FONT};-o;${OUT}/sdf"
             "infer;${pack}"  "edit;${pack};--target;t.png;-o;${OUT}/e.nocpack"
             "atlas;${FONT};-o;${OUT}/a.png"  "scene;-o;${OUT}/s.png"
             "bake;${FONT};-o;${OUT}/m.nocpack;--mix;1,2,3")
  run_noc(${args})
  list(GET args 0 cmd)
  string(REGEX MATCHALL "noc ${cmd}:" prefixes "${err}")
  list(LENGTH prefixes n)
  if(rc EQUAL 0 OR NOT n EQUAL 1 OR NOT err MATCHES "^noc ${cmd}: error \\(invalid argument\\): ")
    message(FATAL_ERROR "expected one 'noc ${cmd}: error (invalid argument): ...':\n${log}")
  endif()
endforeach()
# -o and --out on every command that writes (sdf, infer and eval write into a folder).
foreach(flag -o --out)
  run_noc(sdf "${FONT}" --chars a ${flag} "${OUT}/sdf${flag}")
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/sdf${flag}/Arimo-Regular/U+0061.png")
    message(FATAL_ERROR "noc sdf ${flag} DIR wrote no texture:\n${log}")
  endif()
  run_noc(infer "${pack}" ${flag} "${OUT}/infer${flag}")
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/infer${flag}/tiny/U+0061.png")
    message(FATAL_ERROR "noc infer ${flag} DIR wrote no texture:\n${log}")
  endif()
  run_noc(render "${pack}" --text ab ${flag} "${OUT}/render${flag}.png")
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/render${flag}.png")
    message(FATAL_ERROR "noc render ${flag} FILE wrote no image:\n${log}")
  endif()
endforeach()
run_noc(eval --fonts "${FONT}" --packs "${pack}" --chars ab -o "${OUT}/eval")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/eval/metrics.json")
  message(FATAL_ERROR "noc eval -o DIR wrote no metrics.json:\n${log}")
endif()
# The same --device everywhere a device is used; an unknown one fails before any output.
foreach(cmd devices sdf bake infer eval render scene edit atlas)
  run_noc(${cmd} --help)
  if(NOT out MATCHES "\n  --device D  ")
    message(FATAL_ERROR "noc ${cmd} --help lists no --device D:\n${log}")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT}/dev")
expect_one_line_error(1 "no OpenCL device" "no-such-device"
                      render "${pack}" --text ab --device no-such-device -o "${OUT}/dev/x.png")
no_files("${OUT}/dev")
# --help shows each option's default.
run_noc(bake --help)
if(NOT out MATCHES "--iterations N +training steps \\(default: 3000\\)"
   OR NOT out MATCHES "--lr X +Adam's learning rate \\(default: 0.01\\)")
  message(FATAL_ERROR "noc bake --help does not show the defaults:\n${log}")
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
