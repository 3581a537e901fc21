# noc refine and noc bake --image-loss end to end: a small bake refined by the image phase scores
# higher at `noc eval --infer-size 512` against the vector reference, records the phase in the
# pack (noc info) and leaves the input pack as it was; bad input is one error line before any
# work (another font, a missing pack, an image option without --image-loss, a bad number).
#
#   cmake -DNOC=noc -DFONT=fonts/EBGaramond-Regular.ttf -DFONT2=fonts/Arimo-Regular.ttf
#         -DOUT=scratch -P cli_refine.cmake
foreach(v NOC FONT FONT2 OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_refine.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error

set(pack "${OUT}/g.nocpack")
run_noc(bake "${FONT}" --chars g -o "${pack}" --iterations 400 --batch 4096 --no-error-report)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the bake failed\n${log}")
endif()
file(SHA256 "${pack}" pack_hash)

set(refined "${OUT}/refined.nocpack")
run_noc(refine "${pack}" -o "${refined}" --iterations 150 --random-sizes 0)
if(NOT rc EQUAL 0 OR NOT EXISTS "${refined}")
  message(FATAL_ERROR "noc refine failed\n${log}")
endif()
file(SHA256 "${pack}" pack_hash_after)
if(NOT pack_hash_after STREQUAL pack_hash)
  message(FATAL_ERROR "noc refine changed its input pack")
endif()
run_noc(info "${refined}")
if(NOT out MATCHES "image_phase: 150 iterations")
  message(FATAL_ERROR "noc info shows no image phase\n${log}")
endif()

# The vector PSNR at 512 of each pack: eval's Overall row, the vector column, and unrounded
# from its metrics.json (overall.vector.psnr), which the table shows to two decimals.
function(vector_psnr p var)
  run_noc(eval --fonts "${FONT}" --packs "${p}" --chars g --infer-size 512
          --out "${OUT}/eval-${var}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "\\| Overall \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| ([0-9.]+) \\|")
    message(FATAL_ERROR "noc eval failed\n${log}")
  endif()
  set(shown ${CMAKE_MATCH_1})
  json_number("${OUT}/eval-${var}/metrics.json" exact overall vector psnr)
  to_micro("${exact}" e)
  to_micro("${shown}" s)
  math(EXPR off "${e} - ${s}")
  if(off LESS -5000 OR off GREATER 5000)
    message(FATAL_ERROR "noc eval's table shows ${shown} dB, its metrics.json ${exact}")
  endif()
  set(${var} ${exact} PARENT_SCOPE)
endfunction()
vector_psnr("${pack}" before)
vector_psnr("${refined}" after)
message(STATUS "vector PSNR at 512: ${before} dB baked, ${after} dB refined")
# At least 1 dB sharper, compared unrounded: the 150 steps bring 1.98 dB on PoCL (the unit test
# asks 1 dB of the same phase); a phase whose pixels reach the loss at a tenth of their share
# brings 0.88, which a check of any gain passed.
to_micro("${before}" b)
to_micro("${after}" a)
math(EXPR gain "${a} - ${b}")
if(gain LESS 1000000)
  message(FATAL_ERROR "the refine did not sharpen the glyph by 1 dB: ${before} -> ${after} dB")
endif()

# bake --image-loss: the phase after the SDF steps, recorded too.
set(baked "${OUT}/baked-image.nocpack")
run_noc(bake "${FONT}" --chars g -o "${baked}" --iterations 100 --batch 4096 --no-error-report
        --image-loss --image-iterations 20 --image-random-sizes 0)
if(NOT rc EQUAL 0 OR NOT out MATCHES "then the image phase: 20 iterations")
  message(FATAL_ERROR "bake --image-loss failed\n${log}")
endif()

# Bad input: one line, nothing written.
expect_one_line_error(2 "invalid argument" "not the font the pack was baked from"
                      refine "${pack}" -o "${OUT}/x.nocpack" --font "${FONT2}")
expect_one_line_error(1 "file not found" "no-such.nocpack"
                      refine "${OUT}/no-such.nocpack" -o "${OUT}/y.nocpack")
expect_one_line_error(2 "invalid argument" "--image-weight needs --image-loss"
                      bake "${FONT}" --chars g -o "${OUT}/z.nocpack" --image-weight 0.1)
expect_one_line_error(2 "invalid argument" "--weight"
                      refine "${pack}" -o "${OUT}/w.nocpack" --weight -1)
foreach(f x y z w)
  if(EXISTS "${OUT}/${f}.nocpack")
    message(FATAL_ERROR "a refused command wrote ${OUT}/${f}.nocpack")
  endif()
endforeach()
