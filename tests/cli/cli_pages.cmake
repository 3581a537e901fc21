# A pack of every glyph of Arimo (3,241: more than one texture pool page of 2,048), baked with
# reduced iterations and samples, through noc scene and noc render: the scene samples two pool
# pages in one frame; a text with glyphs on both pages renders bit for bit as it does from a pack
# of just its glyphs (a glyph's model does not depend on the glyphs baked beside it).
#
#   cmake -DNOC=noc -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_pages.cmake
foreach(v NOC FONT OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_pages.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc

set(quick --iterations 1 --batch 32 --samples 64,64 --no-error-report)
set(big "${OUT}/all.nocpack")
run_noc(bake "${FONT}" --all-glyphs -o "${big}" ${quick})
if(NOT rc EQUAL 0 OR NOT out MATCHES "3241 glyphs")
  message(FATAL_ERROR "the all-glyphs bake failed\n${log}")
endif()
run_noc(scene "${big}" --instances 6000 --width 640 --height 360 -o "${OUT}/scene.png")
if(NOT rc EQUAL 0 OR NOT out MATCHES "6000 instances of 3241 glyphs on 2 pool pages")
  message(FATAL_ERROR "noc scene of the 3,241-glyph pack did not use two pool pages\n${log}")
endif()
# 'A' is glyph 36 (page 0); U+03FA and U+20BE are glyphs 2123 and 3232 (page 1).
set(text "AϺ₾")
run_noc(bake "${FONT}" --chars "${text}" -o "${OUT}/three.nocpack" ${quick})
run_noc(render "${big}" --text "${text}" --size 48 -o "${OUT}/from-all.png")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "noc render from the 3,241-glyph pack failed\n${log}")
endif()
run_noc(render "${OUT}/three.nocpack" --text "${text}" --size 48 -o "${OUT}/from-three.png")
file(SHA256 "${OUT}/from-all.png" a)
file(SHA256 "${OUT}/from-three.png" b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "a text on two pool pages renders differently from its own pack")
endif()
message(STATUS "cli.pages: 3,241 glyphs on 2 pool pages, the text renders as from its own pack")
