# The C API's frames (written by capi_test, tests/capi/test_capi.c) against `noc render` of the
# same pack at the same settings, pixel for pixel: RGBA8 byte for byte, GRAY8 as the Rec. 709 luma
# of the CLI's pixels (0.2126 R + 0.7152 G + 0.0722 B, to the nearest integer), with coloured text
# on coloured backgrounds, one of them half transparent.
#
#   cmake -DNOC=build/noc -DPYTHON=/usr/bin/python3 -DFRAMES=build/tests/capi-out -DOUT=scratch
#         -P capi_renders.cmake
foreach(v NOC PYTHON FRAMES OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "capi_renders.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/../cli/cli_common.cmake) # must

set(pack "${FRAMES}/capi.nocpack")
# The settings capi_test baked it with (quick_settings) reached the library: the pack records them.
must(info "${pack}" --json)
file(WRITE "${OUT}/info.json" "${out}")
foreach(kv "iterations;20" "batch;256" "near_samples;2048" "band_samples;1024" "seed;7")
  list(GET kv 0 key)
  list(GET kv 1 want)
  json_number("${OUT}/info.json" got training ${key})
  if(NOT got EQUAL want)
    message(FATAL_ERROR "capi.nocpack: training ${key} is ${got}, capi_test baked it with ${want}")
  endif()
endforeach()
# name;text;size;color;background;padding;the text's colour over the background, 0..255
foreach(case "orange;abba;32;#FF8020;#204060;5;255,128,32"
             "green;baab;27;#10E04080;#C8C8C8;16;108,212,132")
  list(GET case 0 name)
  list(GET case 1 text)
  list(GET case 2 size)
  list(GET case 3 color)
  list(GET case 4 background)
  list(GET case 5 padding)
  list(GET case 6 core)
  must(render "${pack}" --text "${text}" --size ${size} --color "${color}"
       --background "${background}" --padding ${padding} -o "${OUT}/${name}.png")
  execute_process(COMMAND "${PYTHON}" -c [=[
import sys
import numpy as np
from PIL import Image
png, raw, gray, size, core = sys.argv[1:6]
w, h = map(int, open(size).read().split())
cli = np.asarray(Image.open(png).convert("RGBA")).astype(np.int64)
if cli.shape != (h, w, 4):
    sys.exit("noc render made %r, the C API %dx%d" % (cli.shape, w, h))
capi = np.fromfile(raw, dtype=np.uint8).reshape(h, w, 4).astype(np.int64)
diff = np.argwhere(capi != cli)
if len(diff):
    y, x, c = diff[0]
    sys.exit("RGBA8: %d channel values differ, first at (%d, %d) channel %d: C API %d, noc render %d"
             % (len(diff), x, y, c, capi[y, x, c], cli[y, x, c]))
g = np.fromfile(gray, dtype=np.uint8).reshape(h, w).astype(np.float64)
luma = 0.2126 * cli[..., 0] + 0.7152 * cli[..., 1] + 0.0722 * cli[..., 2]
err = np.abs(g - luma)
if err.max() > 0.5 + 1e-9:
    y, x = np.unravel_index(np.argmax(err), err.shape)
    sys.exit("GRAY8 at (%d, %d) is %d, the luma of %r is %.3f" % (x, y, g[y, x], cli[y, x], luma[y, x]))
# Not a blank frame: the padding's corner is the background, and the text's core (its full
# coverage) is the text's colour over it.
want = np.array([int(v) for v in core.split(",")])
ink = int((np.abs(cli[..., :3] - want).max(axis=2) <= 1).sum())
if ink < 20:
    sys.exit("only %d pixels of the text's colour %r" % (ink, want))
if len(np.unique(g)) < 10:
    sys.exit("GRAY8 holds %d levels" % len(np.unique(g)))
print("%s: %dx%d, %d text pixels, GRAY8 within %.3f of the luma" % (png, w, h, ink, err.max()))
]=] "${OUT}/${name}.png" "${FRAMES}/${name}.rgba" "${FRAMES}/${name}.gray" "${FRAMES}/${name}.size"
    "${core}" RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the C API's frame is not noc render's:\n${o}${e}")
  endif()
  message(STATUS "${o}")
endforeach()
