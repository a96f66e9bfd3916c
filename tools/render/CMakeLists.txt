# tools/render - softgl-render: with no MODEL the shading lecture's figures rendered live to
# showcase.png (showcase.c), else a model file to PNG/PPM (model_render.c, model.c). It uses
# only the OSMesa and GL 1.x API, so the same source links to Mesa (softgl-render-mesa).
# Added from the top level only when libpng is found.
# The showcase's sources. softgl-glut's 8x13 glyph tables (generated from public-domain X11
# fonts), its shapes (the teapot: plain GL 1.x calls, no GLUT state) and its safe output files
# (glut_output.c, libc only) are compiled in, so the program needs nothing but an OSMesa library
# and libpng: the same sources link to Mesa.
set(RENDER_SHOWCASE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/main.c
  ${CMAKE_CURRENT_SOURCE_DIR}/options.c
  ${CMAKE_CURRENT_SOURCE_DIR}/image.c
  ${PROJECT_SOURCE_DIR}/src/glut/glut_output.c
  ${CMAKE_CURRENT_SOURCE_DIR}/text.c
  ${CMAKE_CURRENT_SOURCE_DIR}/showcase.c
  ${PROJECT_SOURCE_DIR}/src/glut/glut_font_data.c
  ${PROJECT_SOURCE_DIR}/src/glut/glut_shapes.c)
add_executable(softgl-render ${RENDER_SHOWCASE_SOURCES})
# tests/image holds phong_refine.h, the Phong sheet's refined-Gouraud reference (used by the
# Mesa build; in the softgl build it draws plain triangles).
target_include_directories(softgl-render BEFORE PRIVATE ${SOFTGL_INCLUDE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/glut
                           ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(softgl-render PRIVATE softgl PNG::PNG m)
set_target_properties(softgl-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The same showcase linked to Mesa's OSMesa (system headers, libOSMesa alone, never -lGL: glvnd's
# libGL would take the gl* calls), the reference the tests compare softgl's sheet with. Mesa has
# no GL_WIN_phong_shading, so RENDER_REFERENCE draws the Phong panel's Gouraud stand-in.
find_library(RENDER_OSMESA_LIBRARY NAMES OSMesa)
find_path(RENDER_FREEGLUT_INCLUDE GL/freeglut.h PATHS /usr/include NO_DEFAULT_PATH)
if(RENDER_OSMESA_LIBRARY AND RENDER_FREEGLUT_INCLUDE)
  add_executable(softgl-render-mesa ${RENDER_SHOWCASE_SOURCES})
  set_target_properties(softgl-render-mesa PROPERTIES
    INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR};${PROJECT_SOURCE_DIR}/src/glut;${PROJECT_SOURCE_DIR}/tests/image"
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_compile_definitions(softgl-render-mesa PRIVATE RENDER_REFERENCE)
  target_link_libraries(softgl-render-mesa PRIVATE "${RENDER_OSMESA_LIBRARY}" PNG::PNG m)
endif()

# Model loading (model.c, model_render.c and image_load.c): built when assimp is found (Debian
# libassimp-dev; libjpeg-dev for JPEG textures), into both the softgl and the Mesa build.
# Without assimp main() says that model rendering is not built.
find_package(assimp QUIET)
find_package(JPEG QUIET)
if(assimp_FOUND)
  set(RENDER_MODEL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/model.c
      ${CMAKE_CURRENT_SOURCE_DIR}/model_render.c ${CMAKE_CURRENT_SOURCE_DIR}/image_load.c)
  set(render_targets softgl-render)
  if(TARGET softgl-render-mesa)
    list(APPEND render_targets softgl-render-mesa)
  endif()
  foreach(t ${render_targets})
    target_sources(${t} PRIVATE ${RENDER_MODEL_SOURCES})
    target_compile_definitions(${t} PRIVATE RENDER_HAVE_MODEL)
    target_link_libraries(${t} PRIVATE assimp::assimp)
    if(JPEG_FOUND)
      target_compile_definitions(${t} PRIVATE RENDER_HAVE_JPEG)
      target_link_libraries(${t} PRIVATE JPEG::JPEG)
    endif()
  endforeach()
else()
  message(WARNING "assimp not found: softgl-render is built without model files (Debian: libassimp-dev)")
endif()

# Installed under any prefix, the tool finds the libsoftgl installed beside it.
set_target_properties(softgl-render PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS softgl-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/softgl-render.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
