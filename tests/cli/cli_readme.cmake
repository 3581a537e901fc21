# The README's command reference is the synopsis of every `noc <command> --help` (the usage
# lines, which list each option with its default or placeholder), so the two cannot drift:
# this fails naming the first command whose lines differ. -DUPDATE=ON rewrites the README's
# block from the binary instead (after changing an option).
#
#   cmake -DNOC=build/noc -DREADME=README.md [-DUPDATE=ON] -P cli_readme.cmake
foreach(v NOC README)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cli_readme.cmake needs -D${v}=...")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc

# The commands, from `noc --help`'s list ("  name      summary" under "commands:").
run_noc(--help)
string(FIND "${out}" "\ncommands:\n" at)
if(rc OR at EQUAL -1)
  message(FATAL_ERROR "noc --help lists no commands:\n${log}")
endif()
string(SUBSTRING "${out}" ${at} -1 listing)
string(REGEX MATCHALL "\n  [a-z]+ " names "${listing}")
set(block "")
foreach(name ${names})
  string(STRIP "${name}" cmd)
  run_noc(${cmd} --help)
  # The usage: the lines before the first blank one, "usage: " and its indent taken off.
  string(FIND "${out}" "\n\n" end)
  if(rc OR NOT out MATCHES "^usage: noc ${cmd}" OR end EQUAL -1)
    message(FATAL_ERROR "noc ${cmd} --help has no usage:\n${log}")
  endif()
  math(EXPR len "${end} - 7")
  string(SUBSTRING "${out}" 7 ${len} usage)
  string(REPLACE "\n       " "\n" usage "${usage}")
  set(usage_${cmd} "${usage}\n")
  string(APPEND block "${usage}\n")
endforeach()

# The README's block: the ```sh fence after the marker.
set(marker "<!-- command reference: the usage lines of noc <command> --help")
file(READ "${README}" readme)
string(FIND "${readme}" "${marker}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${README} has no command reference (a line starting '${marker}')")
endif()
string(SUBSTRING "${readme}" ${at} -1 rest)
string(FIND "${rest}" "```sh\n" open)
string(FIND "${rest}" "\n```\n" close)
if(open EQUAL -1 OR close LESS open)
  message(FATAL_ERROR "${README}: no ```sh block after the command reference's marker")
endif()
math(EXPR first "${at} + ${open} + 6")
math(EXPR last "${at} + ${close} + 1")
math(EXPR len "${last} - ${first}")
string(SUBSTRING "${readme}" ${first} ${len} documented)

if(UPDATE)
  string(SUBSTRING "${readme}" 0 ${first} head)
  string(SUBSTRING "${readme}" ${last} -1 tail)
  file(WRITE "${README}" "${head}${block}${tail}")
  message(STATUS "${README}: the command reference rewritten from ${NOC}")
  return()
endif()
if(NOT documented STREQUAL block)
  # Name the first command whose lines differ.
  foreach(name ${names})
    string(STRIP "${name}" cmd)
    string(FIND "${documented}" "${usage_${cmd}}" found)
    if(found EQUAL -1)
      message(FATAL_ERROR "${README}'s command reference differs from noc ${cmd} --help, whose "
                          "usage is:\n${usage_${cmd}}\n(run cmake -DNOC=${NOC} -DREADME=${README} "
                          "-DUPDATE=ON -P ${CMAKE_CURRENT_LIST_FILE} to rewrite it)")
    endif()
  endforeach()
  message(FATAL_ERROR "${README}'s command reference holds more or other lines than the commands' "
                      "usage:\n${block}")
endif()
message(STATUS "the README's command reference matches noc <command> --help for every command")
