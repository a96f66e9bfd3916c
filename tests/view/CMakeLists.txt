# tests/view - softgl-view: a real window on a private Xvfb driven by xdotool, whose screenshots
# must equal softgl-render's images of the same options (view_test.sh, with the PNG comparer
# view_pngcmp.c); the same on softgl-glut's headless backend (view_headless.sh); and its
# failures: missing file, bad options, no display (view_errors.sh). Label "view"; the window
# test is skipped (77) without Xvfb, xdotool or xauth, the model tests without assimp-testmodels.
if(NOT TARGET softgl-view OR NOT TARGET softgl-render OR NOT TARGET image_png_io)
  return()
endif()
set(VIEW_MODELS_DIR /usr/share/assimp/models CACHE PATH "assimp-testmodels' model directory")

# PNG reading and writing: the image tests' png_io (tests/image)
add_executable(view_pngcmp view_pngcmp.c)
target_include_directories(view_pngcmp PRIVATE ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(view_pngcmp PRIVATE image_png_io)

set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(xclose "") # tests/glut_backend's WM_DELETE_WINDOW sender, when built
if(TARGET glut_xclose)
  set(xclose $<TARGET_FILE:glut_xclose>)
endif()
add_test(NAME view.x11 COMMAND bash ${dir}/view_test.sh $<TARGET_FILE:softgl-view>
         $<TARGET_FILE:softgl-render> $<TARGET_FILE:view_pngcmp> ${VIEW_MODELS_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/x11 ${xclose})
add_test(NAME view.headless COMMAND bash ${dir}/view_headless.sh $<TARGET_FILE:softgl-view>
         $<TARGET_FILE:softgl-render> $<TARGET_FILE:view_pngcmp> ${VIEW_MODELS_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/headless)
add_test(NAME view.errors COMMAND bash ${dir}/view_errors.sh $<TARGET_FILE:softgl-view>
         ${VIEW_MODELS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/errors)
set_tests_properties(view.x11 view.headless view.errors PROPERTIES LABELS view SKIP_RETURN_CODE 77 TIMEOUT 300)
if(SOFTGL_SANITIZE) # assimp's own leaks at exit, as for softgl-render's tests
  set_tests_properties(view.x11 view.headless view.errors PROPERTIES
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp")
endif()
