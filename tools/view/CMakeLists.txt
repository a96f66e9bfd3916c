# tools/view - softgl-view MODEL: the interactive model viewer (main.c) in a softgl-glut window.
# It draws with softgl-render's model code (tools/render/model.c through model.h), so its first
# frame is softgl-render's image with the same options. Added from the top level only when
# libpng is found; needs softgl-glut and assimp (Debian libassimp-dev; libjpeg-dev for JPEG
# textures).
set(VIEW_RENDER_DIR ${PROJECT_SOURCE_DIR}/tools/render)
if(NOT TARGET softgl_glut)
  message(WARNING "softgl-glut is not built: softgl-view is not built")
  return()
endif()
if(NOT EXISTS ${VIEW_RENDER_DIR}/model.c)
  message(WARNING "tools/render/model.c is missing: softgl-view is not built")
  return()
endif()
find_package(assimp QUIET)
if(NOT assimp_FOUND)
  message(WARNING "assimp not found: softgl-view is not built (Debian: libassimp-dev)")
  return()
endif()
find_package(JPEG QUIET)

add_executable(softgl-view
  ${CMAKE_CURRENT_SOURCE_DIR}/main.c
  ${VIEW_RENDER_DIR}/model.c
  ${VIEW_RENDER_DIR}/image_load.c
  ${VIEW_RENDER_DIR}/image.c
  ${PROJECT_SOURCE_DIR}/src/glut/glut_output.c
  ${VIEW_RENDER_DIR}/options.c)
# softgl's GL headers before any system ones
target_include_directories(softgl-view BEFORE PRIVATE ${SOFTGL_INCLUDE_DIR} ${VIEW_RENDER_DIR}
                           ${PROJECT_SOURCE_DIR}/src/glut)
# softgl_glut brings softgl
target_link_libraries(softgl-view PRIVATE softgl_glut assimp::assimp PNG::PNG m)
if(JPEG_FOUND)
  target_compile_definitions(softgl-view PRIVATE RENDER_HAVE_JPEG)
  target_link_libraries(softgl-view PRIVATE JPEG::JPEG)
endif()
set_target_properties(softgl-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Installed under any prefix, the viewer finds the libraries installed beside it.
set_target_properties(softgl-view PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS softgl-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/softgl-view.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
