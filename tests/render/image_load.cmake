# tests/render/image_load.cmake - softgl-render's texture decoder (tools/render/image_load.c).
# Included from tests/render/CMakeLists.txt (after ASSIMP_MODELS_DIR and Python3 are set up):
#   render.image_load        image_load_test: TGA and BMP in every variant read, built in memory
#                            and checked pixel by pixel; truncated, corrupted and mutated files
#                            fail cleanly; every PNG type decodes as libpng's simplified reader
#                            does, JPEG still decodes; headers claiming huge sizes (JPEG, PNG,
#                            BMP, TGA decompression bombs) and JPEGs of too many scans are
#                            refused within a second. Links only the decoder.
#   render.image_load.duck   Collada/duck.dae (texture duckCM.tga) renders with its texture: no
#                            "drawn without it" warning and an image unlike its --no-texture one.
# Run with cmake -P (as the duck test does), this file is that test's script instead.

if(CMAKE_SCRIPT_MODE_FILE)
  # -DRENDER=softgl-render -DMODEL=duck.dae -DOUT=output prefix
  if(NOT EXISTS "${MODEL}")
    message("SKIP: ${MODEL} not installed")
    return()
  endif()
  foreach(mode textured untextured)
    set(extra)
    if(mode STREQUAL "untextured")
      set(extra --no-texture)
    endif()
    file(REMOVE "${OUT}_${mode}.ppm")
    execute_process(COMMAND "${RENDER}" "${MODEL}" -o "${OUT}_${mode}.ppm" --size 160x120 ${extra}
                    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 120)
    if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}_${mode}.ppm")
      message(FATAL_ERROR "${mode} render of ${MODEL} failed (${rc}): ${err}")
    endif()
    if(err MATCHES "drawn without it")
      message(FATAL_ERROR "${MODEL} drew without its texture: ${err}")
    endif()
  endforeach()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}_textured.ppm"
                          "${OUT}_untextured.ppm" RESULT_VARIABLE same)
  if(same EQUAL 0)
    message(FATAL_ERROR "${MODEL}: the textured render is the same as the --no-texture one")
  endif()
  message("${MODEL}: textured render differs from the untextured one")
  return()
endif()

if(NOT TARGET PNG::PNG)
  return()
endif()
find_package(JPEG QUIET)
add_executable(image_load_test ${CMAKE_CURRENT_LIST_DIR}/image_load_test.c
               ${PROJECT_SOURCE_DIR}/tools/render/image_load.c)
target_include_directories(image_load_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/render)
target_link_libraries(image_load_test PRIVATE PNG::PNG)
if(JPEG_FOUND)
  target_compile_definitions(image_load_test PRIVATE RENDER_HAVE_JPEG)
  target_link_libraries(image_load_test PRIVATE JPEG::JPEG)
endif()
if(SOFTGL_SANITIZE)
  target_compile_options(image_load_test PRIVATE ${SOFTGL_SANITIZE_FLAGS})
  target_link_options(image_load_test PRIVATE -fsanitize=address,undefined)
endif()
add_test(NAME render.image_load
         COMMAND image_load_test ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(render.image_load PROPERTIES LABELS render TIMEOUT 300)

if(TARGET softgl-render AND Python3_Interpreter_FOUND AND ASSIMP_MODELS_DIR)
  add_test(NAME render.image_load.duck
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:softgl-render>
                   -DMODEL=${ASSIMP_MODELS_DIR}/Collada/duck.dae
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/image_load_duck
                   -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(render.image_load.duck PROPERTIES LABELS render TIMEOUT 300
                       SKIP_REGULAR_EXPRESSION "SKIP:")
  if(SOFTGL_SANITIZE)
    set_tests_properties(render.image_load.duck PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp")
  endif()
endif()
