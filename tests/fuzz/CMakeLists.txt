# tests/fuzz - random GL call sequences against softgl.
#
#   fuzz.gl_calls             ctest (label fuzz): fixed seeds, bounded calls; links softgl, so a
#                             SOFTGL_SANITIZE build runs it under ASan and UBSan
#   sgl_fuzz_gl_calls_fuzzer  libFuzzer target (not a test), built only when the compiler takes
#                             -fsanitize=fuzzer (clang): the library sources compiled again with
#                             coverage instrumentation, ASan and UBSan
find_package(Threads REQUIRED)

add_executable(sgl_fuzz_gl_calls gl_calls.c fuzz_gl.c fuzz_gl.h)
target_include_directories(sgl_fuzz_gl_calls BEFORE PRIVATE ${SOFTGL_INCLUDE_DIR})
target_link_libraries(sgl_fuzz_gl_calls PRIVATE softgl m)
add_test(NAME fuzz.gl_calls COMMAND sgl_fuzz_gl_calls)
# The timeout catches hangs; a normal run takes a few seconds, an ASan one well under a minute.
set_tests_properties(fuzz.gl_calls PROPERTIES LABELS fuzz TIMEOUT 180)

include(CheckCSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_c_source_compiles([[
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }
]] SGL_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)

if(SGL_HAVE_LIBFUZZER)
  set(SGL_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer -g)
  # The library again, instrumented for coverage so the fuzzer sees which paths an input takes.
  add_library(sgl_fuzz_softgl STATIC ${SOFTGL_SOURCES})
  target_include_directories(sgl_fuzz_softgl PUBLIC ${SOFTGL_INCLUDE_DIR}
                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(sgl_fuzz_softgl PRIVATE SGL_BUILDING_LIBRARY)
  target_compile_options(sgl_fuzz_softgl PRIVATE -fsanitize=fuzzer-no-link ${SGL_FUZZ_FLAGS})
  target_link_libraries(sgl_fuzz_softgl PUBLIC m Threads::Threads ${CMAKE_DL_LIBS})

  add_executable(sgl_fuzz_gl_calls_fuzzer gl_calls_fuzzer.c fuzz_gl.c fuzz_gl.h)
  target_include_directories(sgl_fuzz_gl_calls_fuzzer BEFORE PRIVATE ${SOFTGL_INCLUDE_DIR})
  target_compile_options(sgl_fuzz_gl_calls_fuzzer PRIVATE -fsanitize=fuzzer ${SGL_FUZZ_FLAGS})
  target_link_options(sgl_fuzz_gl_calls_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(sgl_fuzz_gl_calls_fuzzer PRIVATE sgl_fuzz_softgl)
endif()
