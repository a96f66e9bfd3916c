# run_scene.cmake - one image test: renders the Mesa llvmpipe reference and
# the softgl candidate of scene NAME and compares them with imgcmp.
#
# cmake -DNAME=scene -DMESA=bin -DSOFTGL=bin -DIMGCMP=bin [-DHPCMP=bin] -DWORK=dir
#       -DOUT=dir -P run_scene.cmake
# Scenes rendered into 16-bit or float buffers also leave their values at full
# precision beside each PNG (reference.png.hp, candidate.png.hp); HPCMP
# compares those too.
# WORK holds this run's images; OUT receives reference, candidate and diff
# images only when the test fails (and is emptied first, so what is there
# always belongs to the latest run).

foreach(var NAME MESA SOFTGL IMGCMP WORK OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_scene.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${WORK}")
set(ref "${WORK}/reference.png")
set(cand "${WORK}/candidate.png")
file(REMOVE "${ref}" "${cand}" "${ref}.hp" "${cand}.hp")

# The reference is always llvmpipe; the candidate runs in the caller's
# environment, whatever GALLIUM_DRIVER it has.
if(DEFINED ENV{GALLIUM_DRIVER})
  set(saved_driver "$ENV{GALLIUM_DRIVER}")
endif()
set(ENV{GALLIUM_DRIVER} llvmpipe)
execute_process(COMMAND "${MESA}" "${ref}" RESULT_VARIABLE rc)
if(DEFINED saved_driver)
  set(ENV{GALLIUM_DRIVER} "${saved_driver}")
else()
  unset(ENV{GALLIUM_DRIVER})
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "image.${NAME}: the Mesa reference renderer failed (${rc})")
endif()

execute_process(COMMAND "${SOFTGL}" "${cand}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(MAKE_DIRECTORY "${OUT}")
  file(COPY "${ref}" DESTINATION "${OUT}")
  message(FATAL_ERROR "image.${NAME}: the softgl renderer failed (${rc}); reference image in ${OUT}")
endif()

execute_process(COMMAND "${IMGCMP}" --name "${NAME}" --out "${OUT}" "${ref}" "${cand}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "image.${NAME}: images differ beyond the thresholds; see ${OUT}")
endif()

if(EXISTS "${ref}.hp" OR EXISTS "${cand}.hp")
  if(NOT DEFINED HPCMP)
    message(FATAL_ERROR "image.${NAME}: full-precision output but no -DHPCMP=...")
  endif()
  execute_process(COMMAND "${HPCMP}" --name "${NAME}" "${ref}.hp" "${cand}.hp"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(MAKE_DIRECTORY "${OUT}")
    file(COPY "${ref}" "${cand}" DESTINATION "${OUT}")
    message(FATAL_ERROR "image.${NAME}: full-precision values differ beyond the thresholds; images in ${OUT}")
  endif()
endif()
