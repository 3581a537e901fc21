# noc bake --shard K/N, noc merge and bake --resume end to end: two bakes of one set are the same
# file, the four parts of a sharded bake (merged in another order) are that file byte for byte,
# parts that do not make a whole are refused in one line without touching the output, and a
# resume without a partial bake (or from one that is not this bake's) bakes or refuses cleanly;
# a bake stopped part-way resumes to the uninterrupted file; parts and partials that differ in
# spread, margin, font hash or face index are refused naming the field.
#
#   cmake -DNOC=build/noc -DFONT=fonts/Arimo-Regular.ttf -DPYTHON=/usr/bin/python3
#         -DMAKE_FONTS=tests/support/make_font_variants.py -DSTOP_BAKE=tests/cli/stop_bake.sh
#         -DOUT=scratch -P cli_shards.cmake
foreach(v NOC FONT PYTHON MAKE_FONTS STOP_BAKE OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_shards.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, must, expect_one_line_error

function(same a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${a}" "${b}" RESULT_VARIABLE r)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "${a} and ${b} differ")
  endif()
endfunction()

# Eleven glyphs, a small model: --model auto would choose from the whole set in every part.
set(bake_args "${FONT}" --chars "A-Ja" --iterations 30 --batch 256 --hidden 32 --no-error-report)
must(bake ${bake_args} -o "${OUT}/one.nocpack")
must(bake ${bake_args} -o "${OUT}/again.nocpack")
same("${OUT}/one.nocpack" "${OUT}/again.nocpack")

foreach(k 1 2 3 4)
  must(bake ${bake_args} --shard ${k}/4 -o "${OUT}/part${k}.nocpack")
endforeach()
if(NOT out MATCHES "slice 4/4 of the set: 2 of 11 glyphs")
  message(FATAL_ERROR "the last part's bake printed:\n${out}")
endif()
must(merge "${OUT}/part3.nocpack" "${OUT}/part1.nocpack" "${OUT}/part4.nocpack"
     "${OUT}/part2.nocpack" -o "${OUT}/merged.nocpack")
same("${OUT}/merged.nocpack" "${OUT}/one.nocpack")

# Refused, and the existing output left as it was.
expect_one_line_error(2 "invalid argument" "slice 2/4 is missing"
  merge "${OUT}/part1.nocpack" "${OUT}/part3.nocpack" "${OUT}/part4.nocpack"
  -o "${OUT}/merged.nocpack")
expect_one_line_error(2 "invalid argument" "is also"
  merge "${OUT}/part1.nocpack" "${OUT}/part1.nocpack" -o "${OUT}/merged.nocpack")
expect_one_line_error(2 "invalid argument" "not a part of a sharded bake"
  merge "${OUT}/one.nocpack" -o "${OUT}/merged.nocpack")
must(bake "${FONT}" --chars "A-Ja" --iterations 31 --batch 256 --hidden 32 --no-error-report
     --shard 2/4 -o "${OUT}/other2.nocpack")
expect_one_line_error(2 "invalid argument" "the training settings differ"
  merge "${OUT}/part1.nocpack" "${OUT}/other2.nocpack" "${OUT}/part3.nocpack"
  "${OUT}/part4.nocpack" -o "${OUT}/merged.nocpack")
same("${OUT}/merged.nocpack" "${OUT}/one.nocpack")
expect_one_line_error(2 "invalid argument" "expected K/N"
  bake ${bake_args} --shard 0/4 -o "${OUT}/bad.nocpack")
expect_one_line_error(2 "invalid argument" "the set has only 11 glyphs"
  bake ${bake_args} --shard 12/12 -o "${OUT}/bad.nocpack")
if(EXISTS "${OUT}/bad.nocpack")
  message(FATAL_ERROR "a refused bake left bad.nocpack")
endif()

# --resume: without a partial bake it bakes from the start (the same file); a leftover that is
# not this bake's partial is refused before training, and the output is not written.
must(bake ${bake_args} --group 4 --resume -o "${OUT}/resumed.nocpack")
if(NOT out MATCHES "to resume from: baking from the first glyph")
  message(FATAL_ERROR "bake --resume without a partial printed:\n${out}")
endif()
same("${OUT}/resumed.nocpack" "${OUT}/one.nocpack")
file(GLOB left LIST_DIRECTORIES false "${OUT}/.resumed.*")
if(EXISTS "${OUT}/resumed.nocpack.partial" OR left)
  message(FATAL_ERROR "a finished bake left its partial file or a scratch file: ${left}")
endif()
file(COPY_FILE "${OUT}/part1.nocpack" "${OUT}/fresh.nocpack.partial")
expect_one_line_error(2 "invalid argument" "cannot resume: the partial bake has no 'partial' note"
  bake ${bake_args} --group 4 --resume -o "${OUT}/fresh.nocpack")
if(EXISTS "${OUT}/fresh.nocpack")
  message(FATAL_ERROR "a refused resume wrote its output")
endif()

# A bake stopped part-way for real, then resumed by the CLI: tests/cli/stop_bake.sh kills it
# with SIGKILL once its first checkpoint is on disk (polled, bounded; no sleep to guess when).
# After that checkpoint ten groups of one glyph are left, each with a checkpoint of its own to
# write and sync, so the bake is still running when the kill arrives: where it died is read back
# from the partial (at least the first group, never all). The same bake uninterrupted runs first:
# the reference, and every kernel it needs is then in the PoCL cache.
must(bake ${bake_args} --group 1 -o "${OUT}/groups.nocpack")
same("${OUT}/groups.nocpack" "${OUT}/one.nocpack")
# stopped_bake(OUT_FILE ARGS...): noc bake ARGS -o OUT_FILE stopped part-way, leaving
# OUT_FILE.partial; sets done (its glyphs, of 11).
function(stopped_bake file)
  execute_process(COMMAND bash "${STOP_BAKE}" "${file}" "${NOC}" bake ${ARGN} -o "${file}"
                  RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e TIMEOUT 400)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "the bake was not stopped part-way (${r}):\n${o}${e}")
  endif()
  run_noc(info "${file}.partial")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "partial: ([0-9]+)/11")
    message(FATAL_ERROR "the stopped bake's partial does not read back:\n${log}")
  endif()
  set(done ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()
stopped_bake("${OUT}/stopped.nocpack" ${bake_args} --group 1)
if(done LESS 1 OR NOT done LESS 11)
  message(FATAL_ERROR "the stopped bake's partial holds ${done} of 11 glyphs")
endif()
file(COPY_FILE "${OUT}/stopped.nocpack.partial" "${OUT}/stopped.partial.copy")
run_noc(bake ${bake_args} --group 1 --resume -o "${OUT}/stopped.nocpack")
if(NOT rc EQUAL 0 OR NOT out MATCHES "resuming from [^\n]*stopped.nocpack.partial: ${done} of 11 glyphs done")
  message(FATAL_ERROR "the resumed bake did not go on from the ${done} glyphs:\n${log}")
endif()
# It trained the groups after the partial's only (its progress lines, one per group: "[K-K/11]").
math(EXPR next "${done} + 1")
if(NOT err MATCHES "\\[${next}-${next}/11\\]" OR err MATCHES "\\[${done}-${done}/11\\]")
  message(FATAL_ERROR "the resumed bake did not start at glyph ${next}:\n${log}")
endif()
# The resumed pack is the uninterrupted one byte for byte (its groups train from the same seeds
# and the partial's models are kept as stored: fp32, as the bake writes them).
same("${OUT}/stopped.nocpack" "${OUT}/groups.nocpack")
if(EXISTS "${OUT}/stopped.nocpack.partial")
  message(FATAL_ERROR "the resumed bake left its partial")
endif()
message(STATUS "a bake stopped at ${done} of 11 glyphs resumed to the uninterrupted pack")

# Another bake's partial, refused before any training, naming what differs; the output is not
# written and the partial stays as it was (for the bake it belongs to). The font
# (tests/support/make_font_variants.py): another build of it under the same name and of the same
# size (one bit of its header's checksum flipped: another SHA-256), and a collection of two
# copies of it, whose faces differ only in their index.
file(MAKE_DIRECTORY "${OUT}/other-build" "${OUT}/collection")
get_filename_component(font_name "${FONT}" NAME)
set(rebuilt "${OUT}/other-build/${font_name}")
set(collection "${OUT}/collection/Arimo-Collection.ttc")
foreach(variant rebuilt collection)
  execute_process(COMMAND "${PYTHON}" "${MAKE_FONTS}" ${variant} "${FONT}" "${${variant}}"
                  RESULT_VARIABLE r ERROR_VARIABLE e)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "make_font_variants.py ${variant} failed: ${e}")
  endif()
endforeach()
file(SIZE "${FONT}" font_bytes)
file(SIZE "${rebuilt}" rebuilt_bytes)
file(SHA256 "${rebuilt}" rebuilt_hash)
file(SHA256 "${FONT}" font_hash)
if(NOT rebuilt_bytes EQUAL font_bytes OR rebuilt_hash STREQUAL font_hash)
  message(FATAL_ERROR "the rebuilt font is not another file of the same size")
endif()
set(collection_args "${collection}" --chars "A-Ja" --iterations 30 --batch 256 --hidden 32
    --no-error-report)
# The collection's face 0, stopped the same way.
stopped_bake("${OUT}/face.nocpack" ${collection_args} --group 1)
file(SHA256 "${OUT}/face.nocpack.partial" face_partial_hash)
file(SHA256 "${OUT}/stopped.partial.copy" partial_hash)
# refused_resume(NAME DETAIL PARTIAL ARGS...): bake ARGS --resume -o NAME.nocpack beside a copy
# of PARTIAL is refused naming DETAIL, writes nothing and leaves the partial as it was.
function(refused_resume name detail partial)
  set(file "${OUT}/${name}.nocpack")
  if(NOT partial STREQUAL "${file}.partial")
    file(COPY_FILE "${partial}" "${file}.partial")
  endif()
  file(SHA256 "${file}.partial" before)
  expect_one_line_error(2 "invalid argument" "cannot resume: the partial bake is another bake's: ${detail}"
    bake ${ARGN} --group 1 --resume -o "${file}")
  file(SHA256 "${file}.partial" after)
  if(EXISTS "${file}" OR NOT before STREQUAL after)
    message(FATAL_ERROR "a refused resume wrote ${file} or changed its partial")
  endif()
endfunction()
refused_resume(spread "the spread differs" "${OUT}/stopped.partial.copy" ${bake_args} --spread 6)
refused_resume(margin "the margin differs" "${OUT}/stopped.partial.copy" ${bake_args} --margin 6)
refused_resume(hash "the font file's SHA-256 differs" "${OUT}/stopped.partial.copy"
  "${rebuilt}" --chars "A-Ja" --iterations 30 --batch 256 --hidden 32 --no-error-report)
refused_resume(face "the font's face index differs" "${OUT}/face.nocpack.partial"
  ${collection_args} --face 1)
file(SHA256 "${OUT}/face.nocpack.partial" face_partial_after)
if(NOT face_partial_after STREQUAL face_partial_hash)
  message(FATAL_ERROR "a refused resume changed the collection bake's partial")
endif()

# Parts that differ in one of those fields, refused by merge naming the field (slice 2/4 baked
# another way); the merged pack written above stays as it was, and a new output is not written.
must(bake ${bake_args} --shard 2/4 --spread 6 -o "${OUT}/spread2.nocpack")
must(bake ${bake_args} --shard 2/4 --margin 6 -o "${OUT}/margin2.nocpack")
must(bake "${rebuilt}" --chars "A-Ja" --iterations 30 --batch 256 --hidden 32 --no-error-report
     --shard 2/4 -o "${OUT}/hash2.nocpack")
must(bake ${collection_args} --shard 1/4 -o "${OUT}/face0-1.nocpack")
must(bake ${collection_args} --shard 2/4 --face 1 -o "${OUT}/face1-2.nocpack")
foreach(field spread margin hash)
  set(detail "the ${field} differs")
  if(field STREQUAL "hash")
    set(detail "the font file's SHA-256 differs")
  endif()
  foreach(target merged new)
    expect_one_line_error(2 "invalid argument" "${field}2.nocpack: ${detail}"
      merge "${OUT}/part1.nocpack" "${OUT}/${field}2.nocpack" "${OUT}/part3.nocpack"
      "${OUT}/part4.nocpack" -o "${OUT}/${target}.nocpack")
  endforeach()
endforeach()
expect_one_line_error(2 "invalid argument" "face1-2.nocpack: the font's face index differs"
  merge "${OUT}/face0-1.nocpack" "${OUT}/face1-2.nocpack" "${OUT}/part3.nocpack"
  "${OUT}/part4.nocpack" -o "${OUT}/new.nocpack")
same("${OUT}/merged.nocpack" "${OUT}/one.nocpack")
if(EXISTS "${OUT}/new.nocpack")
  message(FATAL_ERROR "a refused merge wrote new.nocpack")
endif()
message(STATUS "cli.shards: all checks passed")
