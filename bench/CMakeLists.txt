# bench/ - one benchmark source built against softgl and against Mesa's OSMesa.
# No ctest tests here on purpose: speed is measured with run.sh, never as a unit test.

set(BENCH_WARNINGS -Wall -Wextra)

# softgl-bench: softgl's public headers and library. Built only when the softgl target
# exists, so this directory can also be used on its own against Mesa.
if(TARGET softgl)
  add_executable(softgl-bench bench.c)
  set_target_properties(softgl-bench PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(softgl-bench PRIVATE ${BENCH_WARNINGS})
  target_compile_definitions(softgl-bench PRIVATE BENCH_IMPL="softgl")
  if(SOFTGL_INCLUDE_DIR)
    # BEFORE: softgl's GL/gl.h and GL/osmesa.h must win over the system ones.
    target_include_directories(softgl-bench BEFORE PRIVATE ${SOFTGL_INCLUDE_DIR})
  endif()
  target_link_libraries(softgl-bench PRIVATE softgl m)
endif()

# mesa-bench: system headers and libOSMesa alone. Never link libGL as well: glvnd's libGL
# would take the gl* symbols and every call would silently do nothing.
find_library(OSMESA_LIBRARY OSMesa)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
if(OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR)
  add_executable(mesa-bench bench.c)
  set_target_properties(mesa-bench PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(mesa-bench PRIVATE ${BENCH_WARNINGS})
  target_compile_definitions(mesa-bench PRIVATE BENCH_IMPL="mesa")
  target_include_directories(mesa-bench PRIVATE ${OSMESA_INCLUDE_DIR})
  target_link_libraries(mesa-bench PRIVATE ${OSMESA_LIBRARY} m)
else()
  message(STATUS "bench: libOSMesa not found, mesa-bench not built")
endif()
