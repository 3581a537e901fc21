# noc bake --shard K/N, noc merge and bake --resume end to end: two bakes of one set are the same
# file, the four parts of a sharded bake (merged in another order) are that file byte for byte,
# parts that do not make a whole are refused in one line without touching the output, and a
# resume without a partial bake (or from one that is not this bake's) bakes or refuses cleanly.
#
#   cmake -DNOC=build/noc -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_shards.cmake
foreach(v NOC FONT OUT)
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
