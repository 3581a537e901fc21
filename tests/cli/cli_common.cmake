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
