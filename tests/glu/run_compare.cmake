# run_compare.cmake - runs REF and CAND (each prints its results), keeps both outputs in WORK and
# compares them with COMPARE at tolerance TOL.
#   cmake -DREF=bin -DCAND=bin -DCOMPARE=bin -DTOL=x -DWORK=dir -P run_compare.cmake
foreach(var REF CAND COMPARE TOL WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_compare.cmake: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}")
# The reference always runs on llvmpipe.
set(ENV{GALLIUM_DRIVER} llvmpipe)
execute_process(COMMAND "${REF}" OUTPUT_FILE "${WORK}/reference.txt" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the reference program failed (${rc})")
endif()
unset(ENV{GALLIUM_DRIVER})
execute_process(COMMAND "${CAND}" OUTPUT_FILE "${WORK}/candidate.txt" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the candidate program failed (${rc}); its output: ${WORK}/candidate.txt")
endif()
execute_process(COMMAND "${COMPARE}" "${TOL}" "${WORK}/reference.txt" "${WORK}/candidate.txt"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "outputs differ: ${WORK}/reference.txt and ${WORK}/candidate.txt")
endif()
