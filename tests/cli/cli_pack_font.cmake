# Self-contained packs through the real `noc` binary: a pack alone in an empty folder renders
# with its embedded font; a pack without one finds the font beside it; a different font under
# the pack's font name is refused by its SHA-256, whether beside the pack or given with --font;
# `noc info` shows the identity; the binary names no font folder of the source tree.
#
#   cmake -DNOC=build/noc -DFONT=fonts/Arimo-Regular.ttf -DOTHER=fonts/CarterOne-Regular.ttf
#         -DOUT=scratch -P cli_pack_font.cmake
foreach(v NOC FONT OTHER OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_pack_font.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/bake" "${OUT}/alone" "${OUT}/beside")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, expect_one_line_error

get_filename_component(font_dir "${FONT}" DIRECTORY)
get_filename_component(font_file "${FONT}" NAME)
# No compile-time font folder: the binary holds no path of the folder the test fonts are in.
file(STRINGS "${NOC}" named REGEX "${font_dir}")
if(named)
  message(FATAL_ERROR "the noc binary names the source fonts folder: ${named}")
endif()

set(embedded "${OUT}/bake/embedded.nocpack")
set(bare "${OUT}/bake/bare.nocpack")
run_noc(bake "${FONT}" --chars Helo -o "${embedded}" --iterations 20 --batch 256 --no-error-report)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake failed:\n${log}")
endif()
run_noc(bake "${FONT}" --chars Helo -o "${bare}" --iterations 20 --batch 256 --no-error-report
        --no-embed-font)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc bake --no-embed-font failed:\n${log}")
endif()
# The embedded pack is the bare one plus the font file's bytes.
file(SIZE "${FONT}" font_size)
file(SIZE "${embedded}" embedded_size)
file(SIZE "${bare}" bare_size)
math(EXPR grown "${embedded_size} - ${bare_size}")
message(STATUS "pack of 4 glyphs: ${bare_size} bytes without the font, ${embedded_size} with it (font ${font_size} bytes)")
if(NOT grown EQUAL font_size)
  message(FATAL_ERROR "embedding added ${grown} bytes, the font has ${font_size}")
endif()
# noc info: the identity, with the font file's SHA-256 as CMake computes it.
file(SHA256 "${FONT}" font_sha)
run_noc(info "${embedded}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "SHA-256 ${font_sha}, embedded"
   OR NOT out MATCHES "PostScript name Arimo-Regular, face 0"
   OR NOT out MATCHES "ascender 1854, descender -434, line gap 67, line height 2355")
  message(FATAL_ERROR "noc info does not show the font's identity:\n${log}")
endif()
run_noc(info "${bare}")
if(NOT out MATCHES "SHA-256 ${font_sha}, not embedded")
  message(FATAL_ERROR "noc info of a --no-embed-font pack:\n${log}")
endif()

# A pack copied alone into an empty folder renders: the font comes from the pack.
file(COPY "${embedded}" "${bare}" DESTINATION "${OUT}/alone")
run_noc(render "${OUT}/alone/embedded.nocpack" --text "Hello" -o "${OUT}/alone/hello.png")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/alone/hello.png")
  message(FATAL_ERROR "a pack alone in a folder does not render:\n${log}")
endif()
# The same font given with --font (any name) renders the same image.
file(COPY "${FONT}" DESTINATION "${OUT}/beside")
file(RENAME "${OUT}/beside/${font_file}" "${OUT}/beside/renamed.ttf")
run_noc(render "${OUT}/alone/embedded.nocpack" --text "Hello" --font "${OUT}/beside/renamed.ttf"
        -o "${OUT}/beside/hello-font.png")
file(SHA256 "${OUT}/alone/hello.png" a)
file(SHA256 "${OUT}/beside/hello-font.png" b)
if(NOT rc EQUAL 0 OR NOT a STREQUAL b)
  message(FATAL_ERROR "--font with the pack's own font renders another image:\n${log}")
endif()
# Without an embedded font and nothing beside it: one error asking for --font.
expect_one_line_error(1 "file not found" "pass --font FILE"
                      render "${OUT}/alone/bare.nocpack" --text "Hello" -o "${OUT}/alone/x.png")
# A different font renamed to the pack's font name: refused by hash beside the pack and as
# --font, naming both files; no image written.
file(COPY "${OTHER}" DESTINATION "${OUT}/alone")
get_filename_component(other_file "${OTHER}" NAME)
file(RENAME "${OUT}/alone/${other_file}" "${OUT}/alone/${font_file}")
expect_one_line_error(2 "invalid argument" "${OUT}/alone/${font_file}: not the font the pack was baked from (${OUT}/alone/bare.nocpack; SHA-256"
                      render "${OUT}/alone/bare.nocpack" --text "Hello" -o "${OUT}/alone/x.png")
expect_one_line_error(2 "invalid argument" "the pack's font Arimo-Regular has ${font_sha}"
                      render "${OUT}/alone/embedded.nocpack" --text "Hello"
                      --font "${OUT}/alone/${font_file}" -o "${OUT}/alone/x.png")
if(EXISTS "${OUT}/alone/x.png")
  message(FATAL_ERROR "a refused render wrote an image")
endif()
# The right font beside the bare pack renders.
file(REMOVE "${OUT}/alone/${font_file}")
file(COPY "${FONT}" DESTINATION "${OUT}/alone")
run_noc(render "${OUT}/alone/bare.nocpack" --text "Hello" -o "${OUT}/alone/bare.png")
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/alone/bare.png")
  message(FATAL_ERROR "the pack's font beside it does not render:\n${log}")
endif()
