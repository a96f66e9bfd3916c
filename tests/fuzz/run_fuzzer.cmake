# run_fuzzer.cmake - one bounded libFuzzer run (the fuzz.libfuzzer.* tests), as
#   cmake -DFUZZER=prog -DCORPUS=dir -DWORK=dir -DSECONDS=n -DMAX_LEN=n [-DDICT=file] [-DSEED=n]
#         -P this
# The repository's corpus is read only; what the run finds new goes to WORK/corpus, and a
# crashing, leaking, hanging or memory-hungry input to WORK/artifacts, whose name the failure
# prints: add it to the corpus as a regression once fixed.
foreach(v FUZZER CORPUS WORK SECONDS MAX_LEN)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${v}=... missing")
  endif()
endforeach()
if(NOT IS_DIRECTORY "${CORPUS}")
  message(FATAL_ERROR "no seed corpus at ${CORPUS}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/artifacts")
set(args -max_total_time=${SECONDS} -max_len=${MAX_LEN}
    # the slowest inputs (a 16384x16384 run-length BMP of a few bytes: a 1 GiB calloc and its
    # release) take about half a second; 25 s leaves room for a loaded CI machine and still
    # catches a hang. 2 GiB is twice the largest image the decoders allow.
    -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/)
if(DICT)
  list(APPEND args -dict=${DICT})
endif()
if(DEFINED SEED)
  list(APPEND args -seed=${SEED})
endif()
# TMPDIR: a target's scratch files (model_fuzzer's texture directory) stay in WORK even when a
# crash leaves them behind
execute_process(COMMAND ${CMAKE_COMMAND} -E env TMPDIR=${WORK} "${FUZZER}" ${args} "${WORK}/corpus" "${CORPUS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
file(WRITE "${WORK}/log.txt" "${log}")
file(GLOB found "${WORK}/artifacts/*")
if(NOT rc EQUAL 0 OR found)
  message("${log}")
  message(FATAL_ERROR "${FUZZER} failed (exit ${rc}); inputs that fail: ${found}\n"
                      "Replay one: ${FUZZER} FILE; once fixed, add it to ${CORPUS}/")
endif()
# success: the last lines (coverage, executions per second, peak memory) are enough
string(REGEX MATCHALL "[^\n]*\n" lines "${log}")
list(LENGTH lines n)
math(EXPR from "${n} - 12")
if(from LESS 0)
  set(from 0)
endif()
list(SUBLIST lines ${from} -1 tail)
string(JOIN "" tail ${tail})
message("${tail}")
