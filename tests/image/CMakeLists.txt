# tests/image - image tests: every scene in scenes/ is built against softgl
# and against Mesa's OSMesa, rendered by both, and compared with imgcmp.
#
# Expects (from the top-level project): the shared-library target `softgl`
# (may be defined before or after this directory) and SOFTGL_INCLUDE_DIR,
# the directory holding softgl's GL/gl.h and GL/osmesa.h.

find_package(PNG REQUIRED)
find_library(OSMESA_LIBRARY NAMES OSMesa)
find_library(MATH_LIBRARY m)
if(NOT OSMESA_LIBRARY)
  message(WARNING "tests/image: libOSMesa not found (Debian: libosmesa6-dev); image tests disabled")
  return()
endif()
if(NOT DEFINED SOFTGL_INCLUDE_DIR)
  set(SOFTGL_INCLUDE_DIR "${PROJECT_SOURCE_DIR}/include")
endif()

set(IMAGE_BIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/bin")
set(IMAGE_WARNINGS $<$<C_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# PNG I/O has no GL in it, so one copy serves both variants and imgcmp.
add_library(image_png_io STATIC png_io.c)
target_link_libraries(image_png_io PUBLIC PNG::PNG)
target_include_directories(image_png_io PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(imgcmp imgcmp.c)
target_link_libraries(imgcmp PRIVATE image_png_io ${MATH_LIBRARY})
# Full-precision values of 16-bit and float buffers (harness.c writes them).
add_executable(hpcmp hpcmp.c)
target_link_libraries(hpcmp PRIVATE ${MATH_LIBRARY})

# The harness and helpers include GL headers, so they are compiled once per
# variant. The Mesa variant's INCLUDE_DIRECTORIES is set outright, dropping
# any directory-wide include path that might point at softgl's GL/gl.h.
add_library(image_harness_mesa OBJECT harness.c scene_util.c)
set_target_properties(image_harness_mesa PROPERTIES INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}")
# IMAGE_MESA lets the harness substitute a scene's mesa_format (harness.h).
target_compile_definitions(image_harness_mesa PRIVATE IMAGE_MESA)
add_library(image_harness_softgl OBJECT harness.c scene_util.c)
target_include_directories(image_harness_softgl BEFORE PRIVATE "${SOFTGL_INCLUDE_DIR}")

set(IMAGE_TARGETS imgcmp hpcmp image_png_io image_harness_mesa image_harness_softgl)

file(GLOB IMAGE_SCENE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.c")
list(SORT IMAGE_SCENE_SOURCES)
set(IMAGE_SCENES "")
foreach(src IN LISTS IMAGE_SCENE_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  list(APPEND IMAGE_SCENES ${name})

  # Reference: system headers, libOSMesa alone. Never add -lGL here: glvnd's
  # libGL would take every gl* call and drop it without a context.
  add_executable(${name}_mesa "${src}" $<TARGET_OBJECTS:image_harness_mesa>)
  set_target_properties(${name}_mesa PROPERTIES INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name}_mesa PRIVATE image_png_io "${OSMESA_LIBRARY}" ${MATH_LIBRARY})
  # IMAGE_MESA tells a scene it is the reference build (the Phong scenes draw their reference
  # differently: Gouraud over a refined mesh, since Mesa has no GL_PHONG_WIN).
  target_compile_definitions(${name}_mesa PRIVATE IMAGE_MESA)

  add_executable(${name}_softgl "${src}" $<TARGET_OBJECTS:image_harness_softgl>)
  target_include_directories(${name}_softgl BEFORE PRIVATE "${SOFTGL_INCLUDE_DIR}")
  target_link_libraries(${name}_softgl PRIVATE softgl image_png_io ${MATH_LIBRARY})

  list(APPEND IMAGE_TARGETS ${name}_mesa ${name}_softgl)

  add_test(NAME image.${name}
    COMMAND "${CMAKE_COMMAND}"
      -DNAME=${name}
      -DMESA=$<TARGET_FILE:${name}_mesa>
      -DSOFTGL=$<TARGET_FILE:${name}_softgl>
      -DIMGCMP=$<TARGET_FILE:imgcmp>
      -DHPCMP=$<TARGET_FILE:hpcmp>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name}
      -DOUT=${CMAKE_BINARY_DIR}/test-output/image/${name}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_scene.cmake")
  set_tests_properties(image.${name} PROPERTIES LABELS image TIMEOUT 120)
endforeach()

# 16-bit and float variants: these 8-bit scenes are rendered again into GL_UNSIGNED_SHORT and
# GL_FLOAT buffers (the harness's IMAGE_BUFFER_TYPE), so every path that reads or writes the
# colour buffer (fragment writes, blending, logic ops, masks, clears, glReadPixels,
# glCopyPixels, glDrawPixels, glBitmap, glAccum, glCopyTexImage, row length, Y_UP) is compared
# with Mesa at those precisions too: the PNG in 8 bits, the values in 16-bit units (hpcmp).
# drawpixels_formats is not among them: Mesa 22.3 converts packed pixel types through 8 bits
# before writing them to a 16-bit or float buffer (a 5-bit 28 lands as 231/255, not 28/31) and
# leaves pixel-transfer results above 1 unclamped in float buffers; softgl converts at full
# precision and clamps, as GL 1.x specifies (README).
set(IMAGE_WIDE_SCENES
  format_rgba format_bgra format_argb format_rgb format_bgr format_row_length format_y_down
  blend_factors blend_equation blend_transparent logic_op scissor_colormask colormask_prepass
  alpha_test accum copypixels drawpixels_zoom drawpixels_fragment_ops bitmap_text readpixels
  tex_copyteximage
  fog_linear light_specular shade_flat_smooth stencil_ops)
foreach(variant u16 float)
  if(variant STREQUAL u16)
    set(buffer_type GL_UNSIGNED_SHORT)
  else()
    set(buffer_type GL_FLOAT)
  endif()
  add_library(image_harness_mesa_${variant} OBJECT harness.c scene_util.c)
  set_target_properties(image_harness_mesa_${variant} PROPERTIES
    INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(image_harness_mesa_${variant} PRIVATE IMAGE_MESA
    IMAGE_BUFFER_TYPE=${buffer_type})
  add_library(image_harness_softgl_${variant} OBJECT harness.c scene_util.c)
  target_include_directories(image_harness_softgl_${variant} BEFORE PRIVATE "${SOFTGL_INCLUDE_DIR}")
  target_compile_definitions(image_harness_softgl_${variant} PRIVATE
    IMAGE_BUFFER_TYPE=${buffer_type})
  list(APPEND IMAGE_TARGETS image_harness_mesa_${variant} image_harness_softgl_${variant})
  foreach(name IN LISTS IMAGE_WIDE_SCENES)
    set(src "${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.c")
    set(vname ${name}_${variant})
    add_executable(${vname}_mesa "${src}" $<TARGET_OBJECTS:image_harness_mesa_${variant}>)
    set_target_properties(${vname}_mesa PROPERTIES INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(${vname}_mesa PRIVATE image_png_io "${OSMESA_LIBRARY}" ${MATH_LIBRARY})
    target_compile_definitions(${vname}_mesa PRIVATE IMAGE_MESA)
    add_executable(${vname}_softgl "${src}" $<TARGET_OBJECTS:image_harness_softgl_${variant}>)
    target_include_directories(${vname}_softgl BEFORE PRIVATE "${SOFTGL_INCLUDE_DIR}")
    target_link_libraries(${vname}_softgl PRIVATE softgl image_png_io ${MATH_LIBRARY})
    list(APPEND IMAGE_TARGETS ${vname}_mesa ${vname}_softgl)
    add_test(NAME image.${vname}
      COMMAND "${CMAKE_COMMAND}"
        -DNAME=${vname}
        -DMESA=$<TARGET_FILE:${vname}_mesa>
        -DSOFTGL=$<TARGET_FILE:${vname}_softgl>
        -DIMGCMP=$<TARGET_FILE:imgcmp>
        -DHPCMP=$<TARGET_FILE:hpcmp>
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${vname}
        -DOUT=${CMAKE_BINARY_DIR}/test-output/image/${vname}
        -P "${CMAKE_CURRENT_SOURCE_DIR}/run_scene.cmake")
    set_tests_properties(image.${vname} PROPERTIES LABELS image TIMEOUT 120)
  endforeach()
endforeach()

foreach(t IN LISTS IMAGE_TARGETS)
  set_target_properties(${t} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                        RUNTIME_OUTPUT_DIRECTORY "${IMAGE_BIN_DIR}")
  target_compile_options(${t} PRIVATE ${IMAGE_WARNINGS})
endforeach()
# imgcmp calls mkdir(), which strict C11 headers hide without POSIX.1-2008.
target_compile_definitions(imgcmp PRIVATE _POSIX_C_SOURCE=200809L)

# Noise floor: Mesa llvmpipe against Mesa softpipe on every scene. Always
# passes; prints the table (ctest -V -R image.noise_floor, or
# `make image_noise_floor`) and writes it to test-output/image/noise_floor.txt.
# Scene names are passed comma-separated: a ';' would split the argument.
string(REPLACE ";" "," IMAGE_SCENES_CSV "${IMAGE_SCENES}")
set(IMAGE_NOISE_ARGS
  -DSCENES=${IMAGE_SCENES_CSV}
  -DBIN_DIR=${IMAGE_BIN_DIR}
  -DIMGCMP=$<TARGET_FILE:imgcmp>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/noise_floor
  -DTABLE=${CMAKE_BINARY_DIR}/test-output/image/noise_floor.txt
  -P "${CMAKE_CURRENT_SOURCE_DIR}/noise_floor.cmake")
add_test(NAME image.noise_floor COMMAND "${CMAKE_COMMAND}" ${IMAGE_NOISE_ARGS})
set_tests_properties(image.noise_floor PROPERTIES LABELS image TIMEOUT 600)
list(TRANSFORM IMAGE_SCENES APPEND _mesa OUTPUT_VARIABLE IMAGE_MESA_TARGETS)
add_custom_target(image_noise_floor
  COMMAND "${CMAKE_COMMAND}" ${IMAGE_NOISE_ARGS}
  DEPENDS imgcmp ${IMAGE_MESA_TARGETS}
  USES_TERMINAL
  COMMENT "Image test noise floor: Mesa llvmpipe vs softpipe")
