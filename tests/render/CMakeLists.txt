# tests/render - softgl-render MODEL on Debian's assimp-testmodels: the spider OBJ with its
# textures, Wuson PLY, glTF 2.0 (separate files and a .glb with an embedded texture), an STL and
# a glTF camera must render a non-blank image (textured ones differing from --no-texture); a
# missing file, files assimp rejects and a truncated texture must fail with one line naming the
# file, exit 1 and no output file. Comparison against Mesa's images comes later.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND OR NOT TARGET softgl-render)
  return()
endif()
set(ASSIMP_MODELS_DIR /usr/share/assimp/models CACHE PATH "assimp-testmodels' model directory")
foreach(case spider_obj wuson_ply box_gltf box_glb_embedded spider_stl cameras_gltf
        missing_file empty_obj malformed_obj out_of_memory_off not_a_model bad_texture)
  add_test(NAME render_model_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/model_test.py
                   $<TARGET_FILE:softgl-render> ${ASSIMP_MODELS_DIR} ${case})
  set_tests_properties(render_model_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       LABELS render)
endforeach()
# Under AddressSanitizer softgl-render sets no address-space limit (the shadow memory needs
# terabytes), so assimp's OutOfMemory.off would fill memory; ASan's allocator refuses instead.
if(SOFTGL_SANITIZE)
  set_tests_properties(render_model_out_of_memory_off PROPERTIES
                       ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=4096")
endif()
