# Helpers of the CLI test scripts (include()d by them).
# run_noc(ARGS...): runs ${NOC}; sets rc, out, err and log (all of it, for messages) in the caller.
function(run_noc)
  execute_process(COMMAND "${NOC}" ${ARGN} RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e
                  TIMEOUT 300)
  set(rc "${r}" PARENT_SCOPE)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
  set(log "noc ${ARGN}\n--- exit: ${r}\n--- stdout:\n${o}\n--- stderr:\n${e}" PARENT_SCOPE)
endfunction()

# must(ARGS...): noc ARGS succeeds (else the test fails with its output); sets out.
function(must)
  run_noc(${ARGN})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed:\n${log}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# expect_one_line_error(CODE KIND DETAIL ARGS...): noc ARGS exits with CODE and prints exactly
# one line, of the error form, naming KIND; DETAIL ("" for none) must appear in it.
function(expect_one_line_error code kind detail)
  run_noc(${ARGN})
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "expected exit code ${code}:\n${log}")
  endif()
  # One line: a single newline, at the end.
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  if(NOT lines EQUAL 1 OR NOT err MATCHES "^noc [a-z]+: error \\([a-zA-Z/ -]+\\): .+\n$")
    message(FATAL_ERROR "stderr is not one error line:\n${log}")
  endif()
  list(GET ARGN 0 cmd)
  string(FIND "${err}" "noc ${cmd}: error (${kind}): " at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "expected 'noc ${cmd}: error (${kind}): ...':\n${log}")
  endif()
  if(NOT detail STREQUAL "")
    string(FIND "${err}" "${detail}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the message does not name '${detail}':\n${log}")
    endif()
  endif()
endfunction()

# to_micro(VALUE VAR): the decimal number VALUE (a PSNR as noc prints it, or as string(JSON) reads
# it back from noc's JSON: digits, an optional sign and point, no exponent) in millionths, an integer that math(EXPR) can subtract (it takes
# integers only); digits past the sixth decimal are dropped, an error under 1e-6 of a unit. Fails
# on anything else (an exponent, "null" for a NaN).
function(to_micro value var)
  if(NOT value MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "to_micro: '${value}' is not a plain decimal number")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  string(SUBSTRING "${CMAKE_MATCH_4}000000" 0 6 frac)
  math(EXPR v "${sign}(${whole} * 1000000 + ${frac})")
  set(${var} ${v} PARENT_SCOPE)
endfunction()

# json_number(FILE VAR KEY...): the number at KEY... of the JSON file FILE, as written.
function(json_number file var)
  file(READ "${file}" json)
  string(JSON t ERROR_VARIABLE e TYPE "${json}" ${ARGN})
  if(e)
    message(FATAL_ERROR "${file}: ${ARGN}: ${e}")
  elseif(NOT t STREQUAL "NUMBER")
    message(FATAL_ERROR "${file}: ${ARGN} is not a number but ${t}")
  endif()
  string(JSON v GET "${json}" ${ARGN})
  set(${var} ${v} PARENT_SCOPE)
endfunction()
