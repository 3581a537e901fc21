# noc info --json: one JSON object that Python's json module reads, holding what the text form
# says (version, glyphs and characters, model, sizes, the font's identity and training).
#
#   cmake -DNOC=build/noc -DPYTHON=/usr/bin/python3 -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch
#         -P cli_info_json.cmake
foreach(v NOC PYTHON FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_info_json.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error

set(pack "${OUT}/pack.nocpack")
# Every training and SDF option off its default, so that each must reach the pack to be read back.
run_noc(bake "${FONT}" --chars "aé" -o "${pack}" --iterations 20 --batch 256 --seed 7
        --hidden 32 --no-error-report --lr 0.02 --mix 40,25,35 --samples 3000,2000 --spread 6
        --margin 3)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake failed:\n${log}")
endif()
run_noc(--version)
string(REGEX REPLACE "^noc ([^\n]*)\n$" "\\1" version "${out}")
file(SHA256 "${FONT}" font_sha)
file(SIZE "${FONT}" font_bytes)
run_noc(info "${pack}" --json)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc info --json failed:\n${log}")
endif()
file(WRITE "${OUT}/info.json" "${out}")
set(check [=[
import json, sys
info = json.load(open(sys.argv[1], encoding="utf-8"))
version, sha, size = sys.argv[2], sys.argv[3], int(sys.argv[4])
def expect(what, got, want):
    if got != want:
        sys.exit(f"{what}: {got!r}, expected {want!r}")
expect("noc_version", info["noc_version"], version)
expect("format_version", info["format_version"], 3)
expect("glyph_count", info["glyph_count"], 2)
expect("chars", info["chars"], "aé")
expect("glyph chars", [g["char"] for g in info["glyphs"]], ["a", "é"])
expect("codepoints", [g["codepoint"] for g in info["glyphs"]], [0x61, 0xE9])
expect("texture_size", info["texture_size"], 64)
expect("model hidden", info["model"]["hidden"], 32)
expect("model levels", info["model"]["levels"], 4)
expect("training seed", info["training"]["seed"], 7)
expect("training iterations", info["training"]["iterations"], 20)
expect("training batch", info["training"]["batch"], 256)
expect("training lr", info["training"]["lr"], 0.02)
expect("training mix", [round(v, 9) for v in info["training"]["mix_percent"]], [40, 25, 35])
expect("near samples", info["training"]["near_samples"], 3000)
expect("band samples", info["training"]["band_samples"], 2000)
expect("spread", info["spread"], 6)
expect("margin", info["margin"], 3)
font = info["font"]
expect("font name", font["name"], "Arimo-Regular")
expect("postscript name", font["postscript_name"], "Arimo-Regular")
expect("units per em", font["units_per_em"], 2048)
expect("line height", font["line_height"], 2355)
expect("sha256", font["sha256"], sha)
expect("file bytes", font["file_bytes"], size)
expect("embedded bytes", font["embedded_bytes"], size)
if not info["cache_buffer"]["bytes"] > 0:
    sys.exit("no cache buffer size")
print("ok")
]=])
execute_process(COMMAND "${PYTHON}" -c "${check}" "${OUT}/info.json" "${version}" "${font_sha}"
                        "${font_bytes}"
                RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT r EQUAL 0)
  message(FATAL_ERROR "noc info --json does not describe the pack: ${o}${e}\n${log}")
endif()
# Nothing but the JSON on stdout, and a bad pack is the usual one-line error.
file(WRITE "${OUT}/bad.nocpack" "NOCPACK but not really a pack")
expect_one_line_error(1 "bad pack file" "bad.nocpack" info "${OUT}/bad.nocpack" --json)
