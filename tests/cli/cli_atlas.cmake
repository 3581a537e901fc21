# noc atlas end to end: a pack baked briefly (-DFONT, Arimo: it kerns AV) turned into atlases at
# 32 and 128 px/em and a font's exact atlas; the metadata checked by tests/atlas/check_atlas.py
# (msdf-atlas-gen's fields and units, BMFont text and JSON, yOrigin, kerning), and the reader
# examples/atlas_render.py drawing a sentence from atlas.png + atlas.json alone, compared with
# `noc render` of the same sentence at the same size. Also `noc infer --size` at any N.
# -DNOC -DPYTHON -DCHECK -DREADER -DORIGIN (tests/support/text_origin) -DFONT -DOUT
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}): ${out}${err}")
  endif()
  message(STATUS "${what}: ${out}")
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
function(refused what pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what} was not refused clearly (${rc}): ${out}${err}")
  endif()
endfunction()

# No '.' in the sentence: `noc render` draws a small glyph's saturated texels as a faint grey
# square (the model's 4-texel range spans under half a pixel at 32 px/em), which the atlas does
# not copy (atlas_fields.cpp); the '.' is baked and its atlas box checked all the same.
set(text "AVAST! Wave to Ava")
set(chars "AVSTWaveot!. ")
set(pack "${OUT}/arimo.nocpack")
run("noc bake" "${NOC}" bake "${FONT}" --chars "AVSTWaveot!." -o "${pack}" --iterations 200
    --batch 4096 --no-error-report)

# A pack at 32 px/em with every metadata file, and at 128 with y down.
run("noc atlas 32" "${NOC}" atlas "${pack}" --font "${FONT}" -o "${OUT}/a32.png"
    --json "${OUT}/a32.json" --fnt "${OUT}/a32.fnt" --bmfont-json "${OUT}/a32.bm.json" --size 32)
run("check json 32" "${PYTHON}" "${CHECK}" json "${OUT}/a32.json" "${OUT}/a32.png" 32 4 bottom)
run("check fnt" "${PYTHON}" "${CHECK}" fnt "${OUT}/a32.fnt" "${OUT}/a32.json")
run("check bmfont json" "${PYTHON}" "${CHECK}" bmjson "${OUT}/a32.bm.json" "${OUT}/a32.json")
run("check kerning" "${PYTHON}" "${CHECK}" kern "${OUT}/a32.json" 65 86)
run("noc atlas 128" "${NOC}" atlas "${pack}" --font "${FONT}" -o "${OUT}/a128.png"
    --json "${OUT}/a128.json" --size 128 --pxrange 8 --padding 2 --yorigin top --format png16)
run("check json 128" "${PYTHON}" "${CHECK}" json "${OUT}/a128.json" "${OUT}/a128.png" 128 8 top)

# Both texture pool backends infer the same atlas (images: the default on GPUs).
foreach(backend image buffer)
  run("noc atlas ${backend}" "${NOC}" atlas "${pack}" --font "${FONT}" -o "${OUT}/${backend}.png"
      --json "${OUT}/${backend}.json" --size 64 --format png16 --backend ${backend})
endforeach()
run("backends agree" "${PYTHON}" "${CHECK}" rms "${OUT}/image.png" "${OUT}/buffer.png" 0.01)

# A pack is known by its contents, not its name.
configure_file("${pack}" "${OUT}/renamed.bin" COPYONLY)
run("noc atlas renamed pack" "${NOC}" atlas "${OUT}/renamed.bin" --font "${FONT}" -o "${OUT}/rn.png"
    --json "${OUT}/rn.json" --size 32)
run("renamed pack's atlas" "${PYTHON}" "${CHECK}" rms "${OUT}/rn.png" "${OUT}/a32.png" 0.01)

# A font's exact atlas, both y origins, and several pages when one is full.
run("noc atlas font" "${NOC}" atlas "${FONT}" --chars "${chars}" -o "${OUT}/f.png"
    --json "${OUT}/f.json" --size 32)
run("check font json" "${PYTHON}" "${CHECK}" json "${OUT}/f.json" "${OUT}/f.png" 32 4 bottom)
run("noc atlas font top" "${NOC}" atlas "${FONT}" --chars "${chars}" -o "${OUT}/ft.png"
    --json "${OUT}/ft.json" --size 32 --yorigin top)
run("check flip" "${PYTHON}" "${CHECK}" flip "${OUT}/f.json" "${OUT}/ft.json")
run("noc atlas pages" "${NOC}" atlas "${FONT}" --chars "A-Za-z" -o "${OUT}/p.png"
    --json "${OUT}/p.json" --size 48 --max-page 128 --no-kerning)
if(NOT EXISTS "${OUT}/p-1.png" OR NOT EXISTS "${OUT}/p-2.png")
  message(FATAL_ERROR "no second and third page: ${last_out}")
endif()
file(READ "${OUT}/p.json" pj)
if(NOT pj MATCHES "\"pages\":[3-9]" OR NOT pj MATCHES "\"page\":2")
  message(FATAL_ERROR "the JSON does not name the pages: ${pj}")
endif()

# msdf-atlas-gen's other types: msdf (RGB) and mtsdf (RGBA) from the font, --charset as bake
# reads it (the space is added though the file does not list it), mtsdf from the pack too.
file(WRITE "${OUT}/chars.txt" "'A', 'V', \"STWaveot!.\"\n")
foreach(type msdf mtsdf psdf)
  run("noc atlas font ${type}" "${NOC}" atlas "${FONT}" --charset "${OUT}/chars.txt" --type ${type}
      -o "${OUT}/f-${type}.png" --json "${OUT}/f-${type}.json" --bmfont-json "${OUT}/f-${type}.bm.json"
      --size 32)
  run("check font ${type} json" "${PYTHON}" "${CHECK}" json "${OUT}/f-${type}.json"
      "${OUT}/f-${type}.png" 32 4 bottom ${type})
  run("check ${type} bmfont json" "${PYTHON}" "${CHECK}" bmjson "${OUT}/f-${type}.bm.json"
      "${OUT}/f-${type}.json")
endforeach()
run("noc atlas pack mtsdf" "${NOC}" atlas "${pack}" --font "${FONT}" --type mtsdf
    -o "${OUT}/a32-mtsdf.png" --json "${OUT}/a32-mtsdf.json" --size 32 --yorigin top)
run("check pack mtsdf json" "${PYTHON}" "${CHECK}" json "${OUT}/a32-mtsdf.json"
    "${OUT}/a32-mtsdf.png" 32 4 top mtsdf)

# The reader against noc render, same sentence, same size, same frame (the 16-pixel padding):
# "render size;atlas;the per-pixel RMS (of 255) it keeps to". Measured (Arimo, 200 iterations):
# 2.41 at 32 from the 32 px/em atlas, 1.65 at 128 from the 128 px/em atlas, 1.02 at 32 from the
# 128 one. 32 px/em is the format's own limit, not the models': the font's exact atlas at 32
# px/em gives 2.20 against noc render and 2.67 against the exact 128 px/em atlas at 32 px.
# The font's msdf and mtsdf atlases at 32 px/em give 1.63 (their corners stay sharp), and so
# does the pack's mtsdf (its colour channels are the font's; the median ignores the alpha).
foreach(case "32;a32;2.6" "128;a128;1.9" "32;a128;1.3" "32;f-msdf;1.9" "32;f-mtsdf;1.9"
        "32;a32-mtsdf;1.9")
  list(GET case 0 size)
  list(GET case 1 atlas)
  list(GET case 2 limit)
  if(NOT EXISTS "${OUT}/render${size}.png")
    run("noc render ${size}" "${NOC}" render "${pack}" --font "${FONT}" --text "${text}"
        --size ${size} -o "${OUT}/render${size}.png")
    if(NOT last_out MATCHES "baseline origin ([-0-9.]+),([-0-9.]+)")
      message(FATAL_ERROR "noc render does not say where the baseline starts: ${last_out}")
    endif()
    set(render_origin_${size} "${CMAKE_MATCH_1} ${CMAKE_MATCH_2}")
  endif()
  run("text origin" "${ORIGIN}" "${pack}" "${FONT}" "${text}" ${size} 16)
  string(STRIP "${last_out}" o)
  string(REPLACE " " ";" o "${o}")
  list(GET o 0 ox)
  list(GET o 1 oy)
  # The origin noc render prints is the one its layout used (text_origin recomputes it).
  if(NOT "${ox} ${oy}" STREQUAL "${render_origin_${size}}")
    message(FATAL_ERROR "noc render's baseline origin ${render_origin_${size}} is not ${ox} ${oy}")
  endif()
  list(GET o 2 w)
  list(GET o 3 h)
  run("atlas reader ${size} from ${atlas}" "${PYTHON}" "${READER}" "${OUT}/${atlas}.json" "${text}"
      "${OUT}/reader${size}-${atlas}.png" --size ${size} --origin "${ox},${oy}" --canvas "${w},${h}")
  run("rms ${size} from ${atlas}" "${PYTHON}" "${CHECK}" rms "${OUT}/reader${size}-${atlas}.png"
      "${OUT}/render${size}.png" ${limit})
endforeach()

# Bad input: one clear message before any work.
refused("pxrange 0" "pxrange" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png" --json "${OUT}/x.json"
        --pxrange 0)
refused("format" "--format" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png" --json "${OUT}/x.json"
        --format tiff)
refused("format vs name" "does not match" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png"
        --json "${OUT}/x.json" --format exr)
refused("yorigin" "yorigin" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png" --json "${OUT}/x.json"
        --yorigin sideways)
refused("no json" "--json" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png")
refused("type" "--type" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png" --json "${OUT}/x.json"
        --type rgb)
refused("no charset file" "nothing\\.txt" "${NOC}" atlas "${FONT}" -o "${OUT}/x.png"
        --json "${OUT}/x.json" --charset "${OUT}/nothing.txt")
refused("font missing char" "no glyph for U\\+3041" "${NOC}" atlas "${FONT}" --chars "Aぁ"
        -o "${OUT}/x.png" --json "${OUT}/x.json")
refused("missing char" "no glyph" "${NOC}" atlas "${pack}" --font "${FONT}" --chars "Q"
        -o "${OUT}/x.png" --json "${OUT}/x.json")
if(EXISTS "${OUT}/x.png" OR EXISTS "${OUT}/x.json")
  message(FATAL_ERROR "a refused atlas left files behind")
endif()

# noc infer at sizes that are not powers of two, and sizes refused.
run("noc infer 100" "${NOC}" infer "${pack}" --out "${OUT}/inf" --size 100)
run("infer size" "${PYTHON}" -c
    "from PIL import Image; import sys; im = Image.open(sys.argv[1]); assert im.size == (100, 100), im.size; print(im.size)"
    "${OUT}/inf/arimo/U+0041.png")
refused("infer 4" "--size: must be in 8\\.\\.2048" "${NOC}" infer "${pack}" --out "${OUT}/inf4" --size 4)
refused("infer 5000" "--size: must be in 8\\.\\.2048" "${NOC}" infer "${pack}" --out "${OUT}/inf5" --size 5000)
