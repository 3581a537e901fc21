# The hardening findings (issue 16; l. on: its second round) end to end through `noc`: crafted
# fonts (fontTools, tests/support/make_hostile_fonts.py), packs of any texture size
# (make_test_pack), outputs that must be refused, signals, huge files, untrusted strings and memory limits. Each block names its
# finding and fails the script with the command's output when the behaviour regresses.
#
#   cmake -DNOC=noc -DMAKE_PACK=make_test_pack -DPYTHON=/usr/bin/python3
#         -DMAKE_FONTS=tests/support/make_hostile_fonts.py -DFONT=fonts/Arimo-Regular.ttf
#         -DOUT=scratch -P cli_hardening.cmake
string(TIMESTAMP script_start "%s")
foreach(v NOC MAKE_PACK PYTHON MAKE_FONTS FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "" OR "${${v}}" MATCHES "-NOTFOUND$")
    message(FATAL_ERROR "cli_hardening.cmake needs -D${v}=... (got '${${v}}')")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(D "${OUT}/work")
file(MAKE_DIRECTORY "${D}")
get_filename_component(font_stem "${FONT}" NAME_WE)

# A build with AddressSanitizer (tools/noc-test runs this script there too) is slower, and its
# shadow memory cannot live under an address-space limit: time bounds are scaled and the
# `ulimit -v` runs go without the limit there.
file(STRINGS "${NOC}" asan_marker REGEX "AddressSanitizer" LIMIT_COUNT 1)
if(asan_marker)
  set(sanitized TRUE)
  set(slow 4)
  message(STATUS "noc is built with AddressSanitizer: time bounds x${slow}, no ulimit -v")
else()
  set(sanitized FALSE)
  set(slow 1)
endif()

# --- helpers ------------------------------------------------------------------------------------
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc

# A wrapper that measures one command: wall seconds and the child's peak RSS (KiB), written to a
# file; it kills the command past a limit (so nothing outlives the check) and passes its exit on.
set(measure "${OUT}/measure.py")
file(WRITE "${measure}" [=[
import resource, subprocess, sys, time
report, limit, cmd = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
start = time.monotonic()
try:
    rc = subprocess.call(cmd, timeout=limit)
except subprocess.TimeoutExpired:
    rc = 124
wall = time.monotonic() - start
rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
with open(report, "w") as f:
    f.write("%.3f;%d" % (wall, rss))
sys.exit(rc if rc >= 0 else 128 - rc)
]=])

# run_measured(LIMIT ARGS...): run_noc, measured; also sets seconds and rss_kib.
function(run_measured limit)
  set(report "${OUT}/measure.txt")
  file(REMOVE "${report}")
  execute_process(COMMAND "${PYTHON}" "${measure}" "${report}" "${limit}" "${NOC}" ${ARGN}
                  RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT EXISTS "${report}")
    message(FATAL_ERROR "the measuring wrapper failed (${r}): ${o}${e}")
  endif()
  file(READ "${report}" m)
  list(GET m 0 s)
  list(GET m 1 k)
  set(rc "${r}" PARENT_SCOPE)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
  set(seconds "${s}" PARENT_SCOPE)
  set(rss_kib "${k}" PARENT_SCOPE)
  set(log "noc ${ARGN}\n--- exit: ${r}, ${s} s, peak RSS ${k} KiB\n--- stdout:\n${o}\n--- stderr:\n${e}"
      PARENT_SCOPE)
endfunction()

# expect_ok(WHAT): the last command succeeded.
function(expect_ok what)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: failed\n${log}")
  endif()
endfunction()

# expect_refused(WHAT TEXT...): the last command exited non-zero (and was not killed by a timeout)
# and its stderr holds each TEXT literally.
function(expect_refused what)
  if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$")
    message(FATAL_ERROR "${what}: expected a refusal with a non-zero exit\n${log}")
  endif()
  foreach(text ${ARGN})
    string(FIND "${err}" "${text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: the message does not say '${text}'\n${log}")
    endif()
  endforeach()
endfunction()

# expect_no_temporaries(WHAT DIR...): no hidden temporary (.name.<boot>-<pid>-<n>.noctmp.ext) or
# output lock (.name.noclock) in the folders.
function(expect_no_temporaries what)
  foreach(dir ${ARGN})
    file(GLOB left LIST_DIRECTORIES false "${dir}/.*noctmp*" "${dir}/.*noclock")
    if(left)
      message(FATAL_ERROR "${what}: temporary files left behind: ${left}")
    endif()
  endforeach()
endfunction()

# copy_file(FROM TO): a byte copy (file(COPY_FILE) needs CMake 3.21; the project asks for 3.20).
function(copy_file from to)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E copy "${from}" "${to}" RESULT_VARIABLE r
                  ERROR_VARIABLE e)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "cannot copy ${from} to ${to}: ${e}")
  endif()
endfunction()

# tiny_bake(FONT CHARS PACK [ARGS...]): a bake of seconds, which must succeed.
function(tiny_bake font chars pack)
  run_noc(bake "${font}" --chars "${chars}" -o "${pack}" --iterations 20 --batch 256 ${ARGN})
  if(NOT rc EQUAL 0 OR NOT EXISTS "${pack}")
    message(FATAL_ERROR "a tiny bake of ${font} failed\n${log}")
  endif()
  set(log "${log}" PARENT_SCOPE)
endfunction()

# --- the crafted fonts ----------------------------------------------------------------------------
set(fonts "${OUT}/fonts")
execute_process(COMMAND "${PYTHON}" "${MAKE_FONTS}" "${fonts}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${fonts}/polygons.ttf" OR NOT EXISTS "${fonts}/twin.ttf")
  message(FATAL_ERROR "cannot make the crafted fonts with ${PYTHON} ${MAKE_FONTS} (${rc}); it "
                      "needs fontTools (Debian's python3-fonttools, installed by tools/setup.sh):\n"
                      "${out}${err}")
endif()
set(polygons "${fonts}/polygons.ttf")
set(twin "${fonts}/twin.ttf")

# --- a. CPU exhaustion from a tiny glyph (finding 2): the 301-point self-intersecting polygon is
# prepared; the 1,001- and 5,001-point ones are refused as too complex, each within 5 s.
math(EXPR limit "5 * ${slow}")
run_measured(120 sdf "${polygons}" --chars A --out "${D}/sdf")
expect_ok("noc sdf of the 301-point polygon")
if(NOT EXISTS "${D}/sdf/polygons/U+0041.png")
  message(FATAL_ERROR "noc sdf of the 301-point polygon wrote no U+0041.png\n${log}")
endif()
if(NOT seconds LESS limit)
  message(FATAL_ERROR "noc sdf of the 301-point polygon took ${seconds} s (limit ${limit} s)\n${log}")
endif()
foreach(pair "B;U+0042;1001" "C;U+0043;5001")
  list(GET pair 0 c)
  list(GET pair 1 label)
  list(GET pair 2 points)
  run_measured(120 sdf "${polygons}" --chars ${c} --out "${D}/sdf")
  expect_refused("noc sdf of the ${points}-point polygon" "glyph too complex" "${label}")
  if(NOT seconds LESS limit)
    message(FATAL_ERROR "noc sdf of the ${points}-point polygon took ${seconds} s to refuse "
                        "(limit ${limit} s)\n${log}")
  endif()
  message(STATUS "a. ${points}-point polygon refused in ${seconds} s, peak RSS ${rss_kib} KiB")
endforeach()

# --- b. A space kills a bake (finding 4): a glyph with no band texels trains along, alone in its
# group too.
set(space_pack "${D}/space.nocpack")
foreach(group "" "1")
  if(group STREQUAL "")
    set(pack "${space_pack}")
    set(extra "")
  else()
    set(pack "${D}/space-group1.nocpack")
    set(extra --group 1)
  endif()
  tiny_bake("${polygons}" " a" "${pack}" ${extra})
  run_noc(info "${pack}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "glyphs: 2")
    message(FATAL_ERROR "the pack of ' a' (${extra}) does not hold 2 glyphs\n${log}")
  endif()
endforeach()

# --- c. Work and data thrown away (finding 5): outputs are checked before any work, and never
# replace an input.
# A missing output folder: refused at once, before training, naming the folder.
math(EXPR limit "5 * ${slow}")
run_measured(120 bake "${FONT}" --chars ab -o "${D}/no-such-dir/x.nocpack")
expect_refused("noc bake into a missing folder" "no-such-dir" "does not exist")
if(err MATCHES "iteration")
  message(FATAL_ERROR "noc bake into a missing folder trained before refusing\n${log}")
endif()
if(NOT seconds LESS limit)
  message(FATAL_ERROR "noc bake into a missing folder took ${seconds} s to refuse\n${log}")
endif()
if(EXISTS "${D}/no-such-dir")
  message(FATAL_ERROR "noc bake into a missing folder created it\n${log}")
endif()
# A folder as -o.
file(MAKE_DIRECTORY "${D}/a-folder")
run_noc(bake "${FONT}" --chars ab -o "${D}/a-folder" --iterations 20 --batch 256)
expect_refused("noc bake -o FOLDER" "a-folder" "folder")
if(err MATCHES "iteration")
  message(FATAL_ERROR "noc bake -o FOLDER trained before refusing\n${log}")
endif()
# Output = input: bake of a copy of the font onto itself.
file(MAKE_DIRECTORY "${D}/copy")
set(font_copy "${D}/copy/${font_stem}.ttf")
copy_file("${FONT}" "${font_copy}")
file(SHA256 "${FONT}" font_sha)
run_noc(bake "${font_copy}" --chars ab -o "${font_copy}" --iterations 20 --batch 256)
expect_refused("noc bake FONT -o FONT" "also an input")
file(SHA256 "${font_copy}" sha)
if(NOT sha STREQUAL font_sha)
  message(FATAL_ERROR "noc bake FONT -o FONT changed the font\n${log}")
endif()
# Output = input: render of a pack onto the pack (refused by its name first: a render is a PNG).
file(SHA256 "${space_pack}" pack_sha)
run_noc(render "${space_pack}" --font "${polygons}" --text a -o "${space_pack}")
expect_refused("noc render P -o P" "name the file *.png")
file(SHA256 "${space_pack}" sha)
if(NOT sha STREQUAL pack_sha)
  message(FATAL_ERROR "noc render P -o P changed the pack\n${log}")
endif()
# Two fonts of the same file name in two folders would write one output folder.
file(MAKE_DIRECTORY "${D}/d1" "${D}/d2")
copy_file("${FONT}" "${D}/d1/X.ttf")
copy_file("${FONT}" "${D}/d2/X.ttf")
run_noc(sdf "${D}/d1/X.ttf" "${D}/d2/X.ttf" --chars a --out "${D}/sdf-clash")
expect_refused("noc sdf of two fonts named X" "X" "same folder")
if(EXISTS "${D}/sdf-clash/X/U+0061.png")
  message(FATAL_ERROR "noc sdf of two fonts named X wrote before refusing\n${log}")
endif()
expect_no_temporaries("the refused outputs" "${D}" "${D}/a-folder" "${D}/copy" "${D}/d1" "${D}/d2"
                      "${D}/sdf-clash")

# --- d. A kill between write and rename leaves a temporary forever (finding 5): a stale one of a
# dead process (this boot's, its lock free, a minute old) is removed by the next output into its
# folder.
file(READ /proc/sys/kernel/random/boot_id boot)
string(REPLACE "-" "" boot "${boot}")
string(SUBSTRING "${boot}" 0 8 boot)
if(NOT boot MATCHES "^[0-9a-f]+$")
  message(STATUS "d. skipped: no boot id here")
else()
  file(MAKE_DIRECTORY "${D}/stale")
  set(stale "${D}/stale/.x.${boot}-999999-0.noctmp.nocpack")
  file(WRITE "${stale}" "a half-written pack of a process that died")
  execute_process(COMMAND touch -d "1 minute ago" "${stale}")
  tiny_bake("${FONT}" a "${D}/stale/fresh.nocpack" --no-error-report)
  if(EXISTS "${stale}")
    message(FATAL_ERROR "a bake into ${D}/stale left the dead process's temporary ${stale}\n${log}")
  endif()
  expect_no_temporaries("a bake beside a stale temporary" "${D}/stale")
endif()

# --- e. Signals (findings 5 and 9): SIGTERM and SIGQUIT during training end the bake by the
# signal, keep the old pack and leave no temporary.
set(sig_pack "${D}/sig/sig.nocpack")
file(MAKE_DIRECTORY "${D}/sig")
copy_file("${space_pack}" "${sig_pack}")
file(SHA256 "${sig_pack}" old_sha)
math(EXPR wait_start "300 * ${slow}") # tenths of a second for the first progress line
foreach(pair "TERM;15" "QUIT;3")
  list(GET pair 0 sig)
  list(GET pair 1 signo)
  set(sig_log "${D}/sig/bake-${sig}.log")
  # The bake runs in the background; once it reports training, it gets the signal; a watchdog
  # kills it 15 s later if it is still running (rc 137 then).
  set(script "ulimit -c 0
\"${NOC}\" bake \"${FONT}\" --chars ab --iterations 100000 --batch 256 -o \"${sig_pack}\" \
  >\"${sig_log}\" 2>&1 &
p=$!
i=0
while ! grep -q iteration \"${sig_log}\" 2>/dev/null && [ $i -lt ${wait_start} ] && kill -0 $p 2>/dev/null; do
  sleep 0.1; i=$((i+1))
done
kill -${sig} $p
( sleep 15; kill -KILL $p ) >/dev/null 2>&1 &
w=$!
wait $p
rc=$?
kill $w 2>/dev/null
echo rc=$rc")
  execute_process(COMMAND sh -c "${script}" RESULT_VARIABLE shrc OUTPUT_VARIABLE o ERROR_VARIABLE e
                  TIMEOUT 120)
  set(bake_log "")
  if(EXISTS "${sig_log}")
    file(READ "${sig_log}" bake_log)
  endif()
  set(log "sh: ${shrc}\n${o}${e}\n--- the bake's output:\n${bake_log}")
  if(NOT bake_log MATCHES "iteration")
    message(FATAL_ERROR "SIG${sig}: the bake never reported training\n${log}")
  endif()
  math(EXPR want "128 + ${signo}")
  if(o MATCHES "rc=137")
    message(FATAL_ERROR "SIG${sig} did not stop noc bake (still running 15 s later)\n${log}")
  endif()
  if(NOT o MATCHES "rc=${want}")
    message(FATAL_ERROR "noc bake did not end by SIG${sig} (want exit ${want})\n${log}")
  endif()
  file(SHA256 "${sig_pack}" sha)
  if(NOT sha STREQUAL old_sha)
    message(FATAL_ERROR "SIG${sig} during a bake changed the existing pack\n${log}")
  endif()
  expect_no_temporaries("a bake stopped by SIG${sig}" "${D}/sig")
endforeach()

# --- f. Whole-file read (finding 6): a 6 GB sparse non-pack is rejected from its header, with
# at most 16 MiB more peak RSS and a second more wall time than a 100-byte non-pack. (The bounds
# are relative because noc's own start-up, before main, took about 0.6 s and 130 MB while noc
# linked OpenImageIO's 260 libraries. Reading the whole file took 50 s and 6.4 GB.)
file(MAKE_DIRECTORY "${D}/big")
string(REPEAT "x" 100 junk)
file(WRITE "${D}/big/small.nocpack" "${junk}")
run_measured(60 info "${D}/big/small.nocpack")
expect_refused("noc info of a 100-byte non-pack" "bad magic")
set(base_seconds "${seconds}")
set(base_rss "${rss_kib}")
set(big "${D}/big/big.nocpack")
execute_process(COMMAND truncate -s 6G "${big}" RESULT_VARIABLE r ERROR_VARIABLE e)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "cannot make a 6 GB sparse file: ${e}")
endif()
run_measured(60 info "${big}")
file(REMOVE "${big}")
expect_refused("noc info of a 6 GB non-pack" "bad magic")
math(EXPR rss_growth "${rss_kib} - ${base_rss}")
message(STATUS "f. 6 GB non-pack: ${seconds} s, peak RSS ${rss_kib} KiB; 100-byte non-pack: "
               "${base_seconds} s, ${base_rss} KiB")
if(rss_growth GREATER 16384)
  message(FATAL_ERROR "noc info of a 6 GB non-pack used ${rss_growth} KiB more than of a 100-byte "
                      "one\n${log}")
endif()
# (wall times are fractional: the wrapper's Python compares them)
execute_process(COMMAND "${PYTHON}" -c "import sys; sys.exit(${seconds} >= ${base_seconds} + ${slow})"
                RESULT_VARIABLE slow_read)
if(NOT slow_read EQUAL 0)
  message(FATAL_ERROR "noc info of a 6 GB non-pack took ${seconds} s (a 100-byte one "
                      "${base_seconds} s)\n${log}")
endif()

# --- g. Path traversal (finding 1): noc infer names its folder after the pack file, never after
# the font name inside the pack (here "polygons", the pack file is space.nocpack).
run_noc(infer "${space_pack}" --out "${D}/inf")
expect_ok("noc infer")
if(NOT EXISTS "${D}/inf/space/U+0061.png")
  message(FATAL_ERROR "noc infer did not write inf/space/U+0061.png\n${log}")
endif()
if(EXISTS "${D}/inf/polygons")
  message(FATAL_ERROR "noc infer made a folder named by the pack's font name\n${log}")
endif()

# --- h. Unclear errors (finding 9).
# A FIFO as the font: refused at once, never opened (which would block).
file(MAKE_DIRECTORY "${D}/errors")
execute_process(COMMAND mkfifo "${D}/errors/fifo.ttf" RESULT_VARIABLE r ERROR_VARIABLE e)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "mkfifo failed: ${e}")
endif()
execute_process(COMMAND "${NOC}" sdf "${D}/errors/fifo.ttf" --chars a --out "${D}/errors/sdf"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 20)
set(log "noc sdf FIFO\n--- exit: ${rc}\n${out}${err}")
expect_refused("noc sdf of a FIFO" "not a regular file")
# A text file as --font.
file(WRITE "${D}/errors/text.ttf" "this is not a font, only text\n")
run_noc(render "${space_pack}" --font "${D}/errors/text.ttf" --text a -o "${D}/errors/t.png")
expect_refused("noc render --font TEXT-FILE" "not a font")
if(err MATCHES "face index")
  message(FATAL_ERROR "a text file as --font is reported as a face index error\n${log}")
endif()
# Invalid UTF-8 in --text.
string(ASCII 195 40 bad_utf8)
file(WRITE "${D}/errors/bad.txt" "${bad_utf8}")
file(READ "${D}/errors/bad.txt" bad_text)
run_noc(render "${space_pack}" --font "${polygons}" --text "${bad_text}" -o "${D}/errors/u.png")
expect_refused("noc render --text of invalid UTF-8" "malformed UTF-8")
# A diverged training: named as such, not "param 0 is not finite" at the end.
run_noc(bake "${FONT}" --chars ab -o "${D}/errors/diverged.nocpack" --lr 1e30 --iterations 300
        --batch 256)
expect_refused("noc bake --lr 1e30" "training diverged")
if(EXISTS "${D}/errors/diverged.nocpack")
  message(FATAL_ERROR "a diverged bake wrote a pack\n${log}")
endif()
# A truncated font: FreeType's error in words, not only its hex code.
execute_process(COMMAND head -c 100 "${FONT}" OUTPUT_FILE "${D}/errors/truncated.ttf")
run_noc(sdf "${D}/errors/truncated.ttf" --chars a --out "${D}/errors/sdf")
expect_refused("noc sdf of a truncated font" "FreeType error")
if(NOT err MATCHES "\\([A-Za-z][A-Za-z ,'-]*[a-z][a-z][a-z][A-Za-z ,'-]* \\(FreeType error 0x[0-9A-Fa-f]+\\)")
  message(FATAL_ERROR "FreeType's error is only a code, not words\n${log}")
endif()
expect_no_temporaries("the failed commands" "${D}/errors")

# --- i. Silent wrong output (finding 10): --font of another font (same glyph indices and units
# per em, other advances) is refused; the font the pack was baked from renders.
set(pa "${D}/twin/polygons-a.nocpack")
file(MAKE_DIRECTORY "${D}/twin")
tiny_bake("${polygons}" a "${pa}" --no-error-report)
run_noc(render "${pa}" --font "${twin}" --text a -o "${D}/twin/x.png")
expect_refused("noc render --font TWIN" "not the font the pack was baked from")
if(EXISTS "${D}/twin/x.png")
  message(FATAL_ERROR "noc render --font TWIN wrote an image\n${log}")
endif()
run_noc(render "${pa}" --font "${polygons}" --text a -o "${D}/twin/x.png")
expect_ok("noc render --font of the pack's own font")
if(NOT EXISTS "${D}/twin/x.png")
  message(FATAL_ERROR "noc render --font of the pack's own font wrote no image\n${log}")
endif()

# --- j. Memory (finding 3): pool pages sized by what is asked, so a 1024-texel pack renders and
# eval infers at 1024 under an 8 GiB address-space limit.
set(big1024 "${D}/mem/big1024.nocpack")
file(MAKE_DIRECTORY "${D}/mem")
execute_process(COMMAND "${MAKE_PACK}" "${FONT}" a 1024 "${big1024}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${big1024}")
  message(FATAL_ERROR "make_test_pack failed (${rc}): ${out}${err}")
endif()
run_noc(info "${big1024}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "textures 1024x1024")
  message(FATAL_ERROR "make_test_pack wrote no 1024-texel pack\n${log}")
endif()
if(sanitized)
  set(limit_as "")
else()
  set(limit_as "ulimit -v 8388608; ")
endif()
execute_process(COMMAND sh -c "${limit_as}exec \"${NOC}\" render \"${big1024}\" --font \"${FONT}\" --text a -o \"${D}/mem/r1024.png\""
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
set(log "noc render of a 1024-texel pack under '${limit_as}'\n--- exit: ${rc}\n${out}${err}")
expect_ok("noc render of a 1024-texel pack under an 8 GiB address limit")
if(NOT EXISTS "${D}/mem/r1024.png")
  message(FATAL_ERROR "noc render of a 1024-texel pack wrote no image\n${log}")
endif()
set(p64 "${D}/mem/p64.nocpack")
tiny_bake("${FONT}" a "${p64}" --no-error-report)
execute_process(COMMAND sh -c "${limit_as}exec \"${NOC}\" eval --fonts \"${FONT}\" --packs \"${p64}\" --chars a --infer-size 1024 --out \"${D}/mem/e1024\""
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
set(log "noc eval --infer-size 1024 under '${limit_as}'\n--- exit: ${rc}\n${out}${err}")
expect_ok("noc eval --infer-size 1024 under an 8 GiB address limit")
foreach(f metrics.json ${font_stem}/U+0061.png)
  if(NOT EXISTS "${D}/mem/e1024/${f}")
    message(FATAL_ERROR "noc eval --infer-size 1024 did not write ${f}\n${log}")
  endif()
endforeach()

# --- k. Memory of a frame (finding 3): a scene's memory grows with its pixels by what the frame
# itself needs (an RGBA8 frame on the device and its copy read back, 8 bytes a pixel on a CPU
# device), not by a multiple of it. Measured as the growth from a 4096² to an 8192² frame.
foreach(side 4096 8192)
  run_measured(${slow}00 scene --packs "${p64}" --instances 200 --width ${side} --height ${side}
               -o "${D}/mem/frame${side}.png")
  expect_ok("noc scene at ${side}x${side}")
  set(rss_${side} ${rss_kib})
endforeach()
math(EXPR grown_bytes "(${rss_8192} - ${rss_4096}) * 1024")
math(EXPR grown_pixels "8192 * 8192 - 4096 * 4096")
math(EXPR per_pixel_x100 "${grown_bytes} * 100 / ${grown_pixels}")
if(sanitized)
  set(per_pixel_limit 2400) # ASan's shadow and quarantine add to every allocation
else()
  set(per_pixel_limit 1200)
endif()
if(per_pixel_x100 GREATER per_pixel_limit)
  message(FATAL_ERROR "noc scene grew by ${per_pixel_x100}/100 bytes per pixel from 4096² to "
                      "8192² (limit ${per_pixel_limit}/100): peak RSS ${rss_4096} and ${rss_8192} KiB")
endif()
message(STATUS "k. a frame costs ${per_pixel_x100}/100 bytes per pixel (peak RSS ${rss_4096} KiB at "
               "4096², ${rss_8192} KiB at 8192²)")

# --- l. Inputs that are not on the input list (second round, finding 7): every command checks
# its outputs against every file it reads (the images a style graph names included) and against
# each other, before any work, and names both options.
set(L "${D}/outset")
file(MAKE_DIRECTORY "${L}")
set(lpack "${L}/base.nocpack")
tiny_bake("${FONT}" Ab "${lpack}" --no-error-report)
must(render "${lpack}" --text A -o "${L}/texture.png")
file(WRITE "${L}/canvas.json"
     [=[{"layers": [{"nodes": [{"type": "image", "file": "texture.png"}]}]}]=])
file(SHA256 "${L}/texture.png" texture_sha)
run_noc(render "${lpack}" --text Ab --style "${L}/canvas.json" -o "${L}/texture.png")
expect_refused("noc render --style S -o S's image" "-o " "canvas.json's image" "also an input")
run_noc(scene --packs "${lpack}" --instances 10 --style "${L}/canvas.json" -o "${L}/texture.png")
expect_refused("noc scene --style S -o S's image" "-o " "canvas.json's image" "also an input")
file(SHA256 "${L}/texture.png" sha)
if(NOT sha STREQUAL texture_sha)
  message(FATAL_ERROR "a style's image was overwritten by an output\n${log}")
endif()
must(render "${lpack}" --text Ab --style "${L}/canvas.json" -o "${L}/styled.png")
run_noc(atlas "${lpack}" -o "${L}/a.png" --json "${L}/a.png")
expect_refused("noc atlas -o A --json A" "-o and --json name the same file")
run_noc(atlas "${lpack}" -o "${L}/b.png" --json "${L}/b.json" --fnt "${L}/b.json")
expect_refused("noc atlas --json J --fnt J" "--json and --fnt name the same file")
run_noc(atlas "${lpack}" -o "${L}/c.png" --json "${L}/c.json" --bmfont-json "${L}/c-2.png")
expect_refused("noc atlas --bmfont-json <page 2>" "--bmfont-json and -o's page 2 name the same file")
if(EXISTS "${L}/a.png" OR EXISTS "${L}/b.png" OR EXISTS "${L}/c.png")
  message(FATAL_ERROR "noc atlas wrote a page before refusing its outputs\n${log}")
endif()

# --- m. Memory before time (second round, finding 8): a group whose training state cannot fit
# is refused before any sample is drawn, saying what it needs and what there is.
file(MAKE_DIRECTORY "${D}/mem8")
math(EXPR limit "60 * ${slow}")
run_measured(${limit} bake "${FONT}" --all-glyphs --samples 4194304,4194304 --group 0
             --iterations 2 -o "${D}/mem8/huge.nocpack")
expect_refused("noc bake --all-glyphs --group 0 --samples 4194304,4194304" "needs" "GiB"
               "4194304 near")
if(seconds GREATER 30 OR EXISTS "${D}/mem8/huge.nocpack")
  message(FATAL_ERROR "the refusal took ${seconds} s (at most 30)\n${log}")
endif()

# Past the check, running out of memory says what was being done (not a bare "out of memory").
if(NOT sanitized)
  execute_process(COMMAND sh -c "ulimit -v 2000000; exec \"${NOC}\" bake \"${FONT}\" --chars A-Z --samples 4194304,4194304 --group 0 --iterations 2 -o \"${D}/mem8/az.nocpack\""
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  set(log "noc bake --chars A-Z --samples 4194304,4194304 under ulimit -v 2000000\n--- exit: ${rc}\n${out}${err}")
  expect_refused("noc bake out of memory" "out of memory while training glyphs 0..26 of 26")
endif()

# --- n. Limits in memory, not time (second round, finding 9): the largest frame the options allow
# is one the image writer writes (refused at once otherwise), and the work is said up front.
run_measured(${limit} scene --packs "${lpack}" --instances 10 --width 16384 --height 16384
             -o "${L}/huge.png")
expect_refused("noc scene 16384x16384" "--width 16384 --height 16384" "8192x8192")
if(seconds GREATER 10)
  message(FATAL_ERROR "the 16384x16384 frame was refused after ${seconds} s\n${log}")
endif()
must(scene --packs "${lpack}" --instances 10 --width 64 --height 32 -o "${L}/small.png")
if(NOT out MATCHES "^scene: 10 instances, 1 frame of 64x32 -> ")
  message(FATAL_ERROR "noc scene does not say its work first:\n${out}")
endif()
must(sdf "${FONT}" --chars ab --render 32 -o "${L}/sdf")
if(NOT out MATCHES "^sdf: 1 font x 2 glyphs, 64x64 textures, renders of 32x32\n")
  message(FATAL_ERROR "noc sdf does not say its work first:\n${out}")
endif()

# --- o. LOW items (second round, finding 10).
# A FIFO as a style image is refused, not waited on forever.
execute_process(COMMAND mkfifo "${L}/fifo.png" RESULT_VARIABLE r)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "mkfifo failed (${r})")
endif()
file(WRITE "${L}/fifo.json" [=[{"layers": [{"nodes": [{"type": "image", "file": "fifo.png"}]}]}]=])
run_measured(20 render "${lpack}" --text A --style "${L}/fifo.json" -o "${L}/fifo-out.png")
expect_refused("noc render --style with a FIFO image" "fifo.png" "not a regular file")
# ... and as an edit target.
run_measured(20 edit "${lpack}" --char A --target "${L}/fifo.png" --iterations 1 -o "${L}/e.png"
             --mode texture)
expect_refused("noc edit --target FIFO" "fifo.png" "not a regular file")
file(REMOVE "${L}/fifo.png")
# Bidirectional controls from a file are escaped, not passed to the terminal.
file(WRITE "${L}/bidi.json"
     [=[{"layers": [{"nodes": [{"type": "image", "file": "evil\u202Egnp.exe"}]}]}]=])
run_noc(render "${lpack}" --text A --style "${L}/bidi.json" -o "${L}/bidi.png")
expect_refused("noc render --style with a bidi control in an image name" "evil\\u202Egnp.exe")

string(TIMESTAMP script_end "%s")
math(EXPR total "${script_end} - ${script_start}")
message(STATUS "cli.hardening: all checks passed in ${total} s")
