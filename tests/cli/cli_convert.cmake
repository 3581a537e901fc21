# noc convert and bake --precision/--compress: parameter storage end to end. fp16 halves the
# parameters' bytes, converting back and forth is stable, the converted pack infers, and bad
# inputs get one line and write nothing.
#
#   cmake -DNOC=build/noc -DPYTHON=/usr/bin/python3 -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch
#         -P cli_convert.cmake
foreach(v NOC PYTHON FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_convert.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, must, expect_one_line_error

# storage_of(PACK VAR): "<precision> <compressed>" from noc info --json.
function(storage_of pack var)
  must(info "${pack}" --json)
  file(WRITE "${OUT}/info.json" "${out}")
  execute_process(COMMAND "${PYTHON}" -c
    "import json,sys; s=json.load(open(sys.argv[1]))['parameter_storage']; print(s['precision'], s['compressed'])"
    "${OUT}/info.json" RESULT_VARIABLE r OUTPUT_VARIABLE o)
  string(STRIP "${o}" o)
  set(${var} "${o}" PARENT_SCOPE)
endfunction()

set(p32 "${OUT}/a.nocpack")
must(bake "${FONT}" --chars "ab" -o "${p32}" --iterations 20 --batch 256 --hidden 32
     --no-error-report --no-embed-font)
storage_of("${p32}" s)
if(NOT s STREQUAL "fp32 False")
  message(FATAL_ERROR "a default bake stores its parameters as ${s}")
endif()

# fp16: the parameters take half the bytes (they are most of a pack without its font).
set(p16 "${OUT}/a16.nocpack")
must(convert "${p32}" --precision fp16 -o "${p16}")
if(NOT out MATCHES "parameters fp32 -> fp16")
  message(FATAL_ERROR "noc convert printed: ${out}")
endif()
storage_of("${p16}" s)
if(NOT s STREQUAL "fp16 False")
  message(FATAL_ERROR "the converted pack stores its parameters as ${s}")
endif()
file(SIZE "${p32}" b32)
file(SIZE "${p16}" b16)
math(EXPR limit "${b32} * 55 / 100")
if(NOT b16 LESS limit)
  message(FATAL_ERROR "fp16 pack ${b16} bytes, fp32 ${b32}: not about half")
endif()
# Back to fp32 and to fp16 again: the same file (fp16 values are exact in fp32).
must(convert "${p16}" --precision fp32 -o "${OUT}/back32.nocpack")
must(convert "${OUT}/back32.nocpack" --precision fp16 -o "${OUT}/again16.nocpack")
file(SHA256 "${p16}" h1)
file(SHA256 "${OUT}/again16.nocpack" h2)
if(NOT h1 STREQUAL h2)
  message(FATAL_ERROR "fp16 -> fp32 -> fp16 changed the pack")
endif()
# zlib on top, kept by a convert that asks only for the precision.
must(convert "${p16}" --compress -o "${OUT}/z.nocpack")
must(convert "${OUT}/z.nocpack" --precision fp16 -o "${OUT}/z2.nocpack")
storage_of("${OUT}/z2.nocpack" s)
if(NOT s STREQUAL "fp16 True")
  message(FATAL_ERROR "compression was not kept: ${s}")
endif()
# A converted pack infers like any other.
must(infer "${OUT}/z2.nocpack" -o "${OUT}/infer")
file(GLOB pngs "${OUT}/infer/z2/*.png")
list(LENGTH pngs n)
if(n LESS 2)
  message(FATAL_ERROR "noc infer of the fp16 zlib pack wrote ${n} PNGs")
endif()
# bake writes the storage asked for directly.
must(bake "${FONT}" --chars "a" -o "${OUT}/b.nocpack" --iterations 5 --batch 256 --hidden 32
     --no-error-report --no-embed-font --precision fp16 --compress)
storage_of("${OUT}/b.nocpack" s)
if(NOT s STREQUAL "fp16 True")
  message(FATAL_ERROR "bake --precision fp16 --compress stored ${s}")
endif()

# Bad inputs: one line each, nothing written.
expect_one_line_error(2 "invalid argument" "--precision" convert "${p32}" --precision fp8 -o "${OUT}/x.nocpack")
expect_one_line_error(2 "invalid argument" "--precision" bake "${FONT}" --precision half -o "${OUT}/x.nocpack")
expect_one_line_error(2 "invalid argument" "" convert "${p32}" --compress --no-compress -o "${OUT}/x.nocpack")
expect_one_line_error(1 "file not found" "nope.nocpack" convert "${OUT}/nope.nocpack" -o "${OUT}/x.nocpack")
expect_one_line_error(1 "I/O error" "${p32}" convert "${p32}" --precision fp16 -o "${p32}")
if(EXISTS "${OUT}/x.nocpack")
  message(FATAL_ERROR "a refused convert wrote its output")
endif()
storage_of("${p32}" s)
if(NOT s STREQUAL "fp32 False")
  message(FATAL_ERROR "a refused convert changed its input")
endif()
message(STATUS "noc convert: fp32 ${b32} bytes, fp16 ${b16}")
