# tests/compat - real clients through softgl's compatibility names (cmake/compat.cmake), each
# compared with the same client on Mesa with the image tests' imgcmp and thresholds: PyOpenGL,
# a GLFW program on GLFW_OSMESA_CONTEXT_API, a Mesa-built binary under softgl-run, a glad-style
# loader through glXGetProcAddressARB, a program rebuilt with the compat .pc files; plus why
# the names are symlinks (two copies, two states), meson's dependency(), and the install
# component. Needs tests/image (imgcmp), Mesa's OSMesa and libpng.
#
# Not under SOFTGL_SANITIZE: an ASan-built libsoftgl cannot be dlopened into, or run under,
# programs that were not linked against the ASan runtime (python3, the Mesa-built binaries).
if(SOFTGL_SANITIZE OR NOT SOFTGL_COMPAT OR NOT TARGET imgcmp)
  return()
endif()
find_program(PKG_CONFIG_EXECUTABLE pkg-config)
find_package(PNG)
if(NOT PKG_CONFIG_EXECUTABLE OR NOT PNG_FOUND)
  message(WARNING "tests/compat: pkg-config or libpng missing; compat tests disabled")
  return()
endif()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

# The loader links no GL library at all (it dlopens them).
add_executable(compat_loader_client loader_client.c)
target_include_directories(compat_loader_client PRIVATE ${dir} ${PNG_INCLUDE_DIRS})
target_link_libraries(compat_loader_client PRIVATE ${PNG_LIBRARIES} ${CMAKE_DL_LIBS})
set(compat_deps softgl_compat imgcmp compat_loader_client)

include(FindPkgConfig)
pkg_check_modules(COMPAT_GLFW QUIET glfw3)
if(COMPAT_GLFW_FOUND)
  # Built as a GLFW program is: GLFW and libpng, no GL library (GLFW dlopens libOSMesa.so.8).
  add_executable(compat_glfw_client glfw_client.c)
  target_include_directories(compat_glfw_client PRIVATE ${dir} ${COMPAT_GLFW_INCLUDE_DIRS} ${PNG_INCLUDE_DIRS})
  target_link_libraries(compat_glfw_client PRIVATE ${COMPAT_GLFW_LINK_LIBRARIES} ${PNG_LIBRARIES} m)
  list(APPEND compat_deps compat_glfw_client)
else()
  message(WARNING "tests/compat: GLFW not found (Debian: libglfw3-dev); compat.glfw disabled")
endif()
# `cmake --build build --target compat_tests` builds what these tests need.
add_custom_target(compat_tests DEPENDS ${compat_deps})

set(args ${CMAKE_BINARY_DIR} ${dir})
add_test(NAME compat.pyopengl COMMAND sh ${dir}/pyopengl_test.sh ${args} ${work}/pyopengl)
add_test(NAME compat.mesa_binary COMMAND sh ${dir}/mesa_binary_test.sh ${args} ${work}/mesa_binary)
add_test(NAME compat.pkgconfig COMMAND sh ${dir}/pkgconfig_test.sh ${args} ${work}/pkgconfig)
add_test(NAME compat.loader COMMAND sh ${dir}/loader_test.sh ${args} ${work}/loader
         $<TARGET_FILE:compat_loader_client>)
add_test(NAME compat.two_copies COMMAND sh ${dir}/two_copies_test.sh ${args} ${work}/two_copies
         $<TARGET_FILE:compat_loader_client>)
add_test(NAME compat.meson COMMAND sh ${dir}/meson_test.sh ${args} ${work}/meson)
add_test(NAME compat.install COMMAND sh ${dir}/install_test.sh ${args} ${work}/install)
set(tests compat.pyopengl compat.mesa_binary compat.pkgconfig compat.loader compat.two_copies
    compat.meson compat.install)
if(COMPAT_GLFW_FOUND)
  add_test(NAME compat.glfw COMMAND sh ${dir}/glfw_test.sh ${args} ${work}/glfw
           $<TARGET_FILE:compat_glfw_client>)
  list(APPEND tests compat.glfw)
endif()
# A freeglut + Mesa binary from tests/glut, run unchanged on softgl-glut through softgl-run.
if(TARGET glut_solar_freeglut AND TARGET glut_freeglut_shim)
  add_test(NAME compat.freeglut_binary COMMAND sh ${dir}/freeglut_binary_test.sh ${args}
           ${work}/freeglut_binary solar $<TARGET_FILE:glut_solar_freeglut>
           $<TARGET_FILE:glut_freeglut_shim> 4 d,y,y,d)
  # one X server start at a time, as tests/glut's own tests
  set_tests_properties(compat.freeglut_binary PROPERTIES RESOURCE_LOCK glut_xvfb)
  list(APPEND tests compat.freeglut_binary)
  add_dependencies(compat_tests glut_solar_freeglut glut_freeglut_shim softgl_glut)
endif()
set_tests_properties(${tests} PROPERTIES LABELS compat SKIP_RETURN_CODE 77 TIMEOUT 300)
