# tests/headers: softgl's public headers agree with Mesa's and compile
# cleanly as C and C++.  Compiling is the test, so each check is a ctest
# test that runs the compiler, not a build target: a failure is reported
# by ctest without breaking the build of everything else.

# Standalone use (a throwaway project adding only this directory) has no
# top-level SOFTGL_INCLUDE_DIR; fall back to the repository's include/.
if(NOT DEFINED SOFTGL_INCLUDE_DIR)
  get_filename_component(SOFTGL_INCLUDE_DIR
    "${CMAKE_CURRENT_SOURCE_DIR}/../../include" ABSOLUTE)
endif()

# Mesa's headers, the reference for every value and prototype.
set(SOFTGL_MESA_INCLUDE_DIR "/usr/include" CACHE PATH
  "Directory holding Mesa's GL/gl.h, GL/glext.h and GL/osmesa.h")

find_program(SOFTGL_SH sh REQUIRED)

set(_hdr_src "${CMAKE_CURRENT_SOURCE_DIR}")
set(_hdr_bin "${CMAKE_CURRENT_BINARY_DIR}")

# Every numeric GL_*/OSMESA_* macro equals Mesa's (exit 77 = skipped when
# Mesa's headers are not installed).
add_test(NAME headers.values
  COMMAND "${SOFTGL_SH}" "${_hdr_src}/check_values.sh"
          "${SOFTGL_INCLUDE_DIR}" "${SOFTGL_MESA_INCLUDE_DIR}"
          "${CMAKE_C_COMPILER}" "${_hdr_bin}/values")

# Every entry point exists in Mesa's headers with a compatible prototype.
add_test(NAME headers.signatures
  COMMAND "${SOFTGL_SH}" "${_hdr_src}/check_signatures.sh"
          "${SOFTGL_INCLUDE_DIR}" "${SOFTGL_MESA_INCLUDE_DIR}"
          "${CMAKE_C_COMPILER}" "${_hdr_bin}/signatures")

set_tests_properties(headers.values headers.signatures
  PROPERTIES SKIP_RETURN_CODE 77)

# compile.c, with warnings as errors, by a C11 and a C++11 compiler.
set(_hdr_warn -Wall -Wextra -Werror -pedantic)

function(softgl_header_compile_test name compiler)
  add_test(NAME ${name}
    COMMAND "${compiler}" ${ARGN} ${_hdr_warn} "-I${SOFTGL_INCLUDE_DIR}"
            -c "${_hdr_src}/compile.c" -o "${_hdr_bin}/${name}.o")
endfunction()

softgl_header_compile_test(headers.compile_c "${CMAKE_C_COMPILER}"
  -std=c11 -Wstrict-prototypes)

# The project may be C only: find a C++ compiler without enabling C++.
include(CheckLanguage)
check_language(CXX)
if(CMAKE_CXX_COMPILER)
  softgl_header_compile_test(headers.compile_cxx "${CMAKE_CXX_COMPILER}"
    -x c++ -std=c++11)
else()
  message(STATUS "tests/headers: no C++ compiler, headers.compile_cxx not added")
endif()

# The project builds warning-free on both gcc and clang: also compile with
# whichever of the two families is not the configured compiler.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set(_hdr_other_c clang)
  set(_hdr_other_cxx clang++)
else()
  set(_hdr_other_c gcc)
  set(_hdr_other_cxx g++)
endif()
find_program(SOFTGL_OTHER_CC NAMES ${_hdr_other_c})
find_program(SOFTGL_OTHER_CXX NAMES ${_hdr_other_cxx})
if(SOFTGL_OTHER_CC)
  softgl_header_compile_test(headers.compile_c_${_hdr_other_c}
    "${SOFTGL_OTHER_CC}" -std=c11 -Wstrict-prototypes)
endif()
if(SOFTGL_OTHER_CXX)
  string(REPLACE "+" "x" _hdr_other_cxx_name "${_hdr_other_cxx}")
  softgl_header_compile_test(headers.compile_cxx_${_hdr_other_cxx_name}
    "${SOFTGL_OTHER_CXX}" -x c++ -std=c++11)
endif()

# ---- softgl against the Khronos registry (gl.xml, Debian package khronos-api) ----
# check_glxml.py exits 77 (skipped) only when gl.xml is missing; build.sh installs it.
set(SOFTGL_GL_XML "/usr/share/khronos-api/gl.xml" CACHE FILEPATH "The Khronos registry's gl.xml")
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  get_filename_component(_hdr_root "${SOFTGL_INCLUDE_DIR}/.." ABSOLUTE)
  set(_glxml ${Python3_EXECUTABLE} "${_hdr_src}/check_glxml.py")
  # The checked-in glext.h, proc_table.c and gl_aliases.c are the generator's output.
  add_test(NAME headers.glxml_generated
    COMMAND ${_glxml} generated "${_hdr_root}" "${SOFTGL_GL_XML}")
  # Headers: glad/GLEW guards, glext.h prototypes, GL_GLEXT_LEGACY, extension macros.
  add_test(NAME headers.glxml_compile
    COMMAND ${_glxml} compile "${_hdr_root}" "${SOFTGL_GL_XML}" "${CMAKE_C_COMPILER}"
            "${_hdr_bin}/glxml_compile")
  set_tests_properties(headers.glxml_generated headers.glxml_compile
    PROPERTIES SKIP_RETURN_CODE 77)
  if(TARGET softgl AND TARGET softgl_static)
    # The resolver, linked against the shared library and against the static one without
    # -rdynamic (ENABLE_EXPORTS OFF): name lookup must not depend on the dynamic symbol table.
    add_executable(glxml_resolve glxml_resolve.c)
    target_link_libraries(glxml_resolve PRIVATE softgl)
    add_executable(glxml_resolve_static glxml_resolve.c)
    target_link_libraries(glxml_resolve_static PRIVATE softgl_static)
    set_target_properties(glxml_resolve glxml_resolve_static PROPERTIES ENABLE_EXPORTS OFF)
    add_test(NAME headers.glxml_names
      COMMAND ${_glxml} names "${_hdr_root}" "${SOFTGL_GL_XML}" "${CMAKE_NM}"
              $<TARGET_FILE:softgl> $<TARGET_FILE:glxml_resolve>
              $<TARGET_FILE:glxml_resolve_static>)
    set_tests_properties(headers.glxml_names PROPERTIES SKIP_RETURN_CODE 77)
    # Every function gl.h and osmesa.h declare is exported (no registry needed).
    add_test(NAME headers.glxml_gl_h_exported
      COMMAND ${_glxml} gl_h "${_hdr_root}" "${CMAKE_NM}" $<TARGET_FILE:softgl>)
  endif()
else()
  message(STATUS "tests/headers: no Python 3, the gl.xml checks are not added")
endif()
