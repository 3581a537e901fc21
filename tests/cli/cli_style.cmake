# Style graphs through the command line: a bake with a wider SDF range, noc render and noc scene
# with the example styles (per-instance styles in the scene) and their PNGs read back, and bad
# style files refused with one message naming the file and node, leaving an existing output as
# it was. (tests/style/test_style_examples.cpp checks the styles' colours exactly.)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(pack "${OUT}/wide.nocpack")
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars "Ag" -o "${pack}" --iterations 20
                        --batch 256 --spread 8 --margin 8
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake --spread 8 --margin 8 failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" info "${pack}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT out MATCHES "margin 8, spread 8 texels")
  message(FATAL_ERROR "the pack does not record its range: ${out}${err}")
endif()
execute_process(COMMAND "${NOC}" bake "${FONT}" --chars "A" -o "${OUT}/no.nocpack" --spread 40
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--spread")
  message(FATAL_ERROR "a spread of 40 was not refused (${rc}): ${out}${err}")
endif()
# check_png(PNG CHECK): CHECK is Python over `a`, the PNG's RGBA pixels (NumPy, rows top
# first); it calls fail(message) when a check fails.
function(check_png png check)
  execute_process(COMMAND "${PYTHON}" -c "import sys
import numpy as np
from PIL import Image
a = np.asarray(Image.open(sys.argv[1]).convert('RGBA')).astype(int)
def fail(m): sys.exit(sys.argv[1] + ': ' + m)
${check}" "${png}" RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "${o}${e}")
  endif()
endfunction()
# Every style on #204060: the padding's corners (16 px from the text's box, past every band of
# these styles at 64 px/em: neon's 0.12 em glow is 7.7 px) are the background; the text is not.
# Neon's core (past 0.045 em inside, where its edge ramp is white and its inner glow has ended)
# is pure white.
set(corners "
for y, x in ((0, 0), (0, -1), (-1, 0), (-1, -1)):
    if list(a[y, x]) != [32, 64, 96, 255]: fail('corner %r is %r, not the background' % ((y, x), list(a[y, x])))
ink = int((np.abs(a[..., :3] - [32, 64, 96]).max(axis=2) > 8).sum())
if ink < 300: fail('only %d pixels drawn' % ink)
white = int((a[..., :3] == 255).all(axis=2).sum())")
foreach(style metal neon canvas)
  execute_process(COMMAND "${NOC}" render "${pack}" --text "Ag gA" --size 64
                          --style "${STYLES}/${style}.json" -o "${OUT}/${style}.png"
                          --background "#204060"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/${style}.png")
    message(FATAL_ERROR "noc render --style ${style}.json failed (${rc}): ${out}${err}")
  endif()
endforeach()
check_png("${OUT}/neon.png" "${corners}
if white < 20: fail('%d white core pixels' % white)")
check_png("${OUT}/metal.png" "${corners}")
check_png("${OUT}/canvas.png" "${corners}")
execute_process(COMMAND "${NOC}" scene --packs "${pack}" --instances 200 --width 320 --height 200
                        --style "${STYLES}/metal.json" --style "${STYLES}/neon.json"
                        -o "${OUT}/scene.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/scene.png")
  message(FATAL_ERROR "noc scene --style --style failed (${rc}): ${out}${err}")
endif()
# The scene's instances alternate between the two styles: neon's white cores are there, and
# pixels of its magenta glow over the black background (red and blue well over green, as
# #FF2AD0 at any coverage).
check_png("${OUT}/scene.png" "
white = int((a[..., :3] == 255).all(axis=2).sum())
r, g, b = a[..., 0], a[..., 1], a[..., 2]
magenta = int(((r > 40) & (b > 0.6 * r) & (g < 0.35 * r)).sum())
if white < 20 or magenta < 50: fail('%d white and %d magenta pixels' % (white, magenta))")
# Bad style files: one message naming the file and the node; the existing image stays.
file(READ "${OUT}/metal.png" before HEX)
foreach(case "unknown_node.json;layer 1, node 2: unknown node type 'sparkle'"
             "wrong_type.json;layer 1, node 1 \\(outer_glow\\): 'radius' must be a number"
             "missing_image.json;layer 1, node 1 \\(image\\): cannot read image 'no-such-texture.png'")
  list(GET case 0 file)
  list(GET case 1 message)
  execute_process(COMMAND "${NOC}" render "${pack}" --text "Ag" --style "${BAD}/${file}"
                          -o "${OUT}/metal.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "${file}: ${message}")
    message(FATAL_ERROR "${file} was not refused clearly (${rc}): ${out}${err}")
  endif()
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines n)
  if(n GREATER 1)
    message(FATAL_ERROR "${file}: more than one line of error: ${err}")
  endif()
endforeach()
file(READ "${OUT}/metal.png" after HEX)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "a refused style changed the existing output")
endif()
execute_process(COMMAND "${NOC}" render "${pack}" --text "Ag" --style "${STYLES}/neon.json"
                        --glow 3 -o "${OUT}/x.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--style and --glow exclude each other")
  message(FATAL_ERROR "--style with --glow was not refused (${rc}): ${out}${err}")
endif()
