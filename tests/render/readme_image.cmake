# readme_image.cmake - renders the showcase with RENDER to OUT and compares it with REFERENCE
# (docs/showcase.png, the README's picture) through IMGCMP. To refresh the picture after an
# intended change: softgl-render -o docs/showcase.png
execute_process(COMMAND ${RENDER} -o ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${RENDER} -o ${OUT} exited ${rc}")
endif()
execute_process(COMMAND ${IMGCMP} --name readme_showcase ${REFERENCE} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "docs/showcase.png is not what softgl-render draws now; refresh it with: softgl-render -o docs/showcase.png")
endif()
