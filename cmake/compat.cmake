# compat.cmake - the standard library names (libOSMesa.so.8, libGL.so.1, libGLU.so.1, freeglut's
# libglut.so.3.12), their pkg-config files and softgl-run, for programs built for or against
# Mesa. They live in a directory of their own (build/compat, and ${libdir}/softgl when
# installed) that nothing searches by default, so Mesa is replaced only where a user asks:
# LD_LIBRARY_PATH (softgl-run), PKG_CONFIG_PATH, or -DSOFTGL_COMPAT_DIR=${libdir}.
#
# Every name is a symlink to the one real file of libsoftgl (or libsoftgl-glu, -glut), never a
# copy. glibc's ld.so recognises an object it has already loaded by device and inode, so a
# program that gets gl* from libGL.so.1 and its context from libOSMesa.so.8 (or softgl-glut,
# which needs libsoftgl.so.0, plus a dlopen of libOSMesa.so.8) has exactly one softgl and one
# current context. A copy would be a second object with its own state: the context made current
# through one name would not exist for the gl* calls of the other (tests/compat/two_copies.sh).
# A program linked with -lOSMesa against these links records DT_NEEDED libsoftgl.so.0, the real
# file's SONAME; the compat directory holds that name too, so one directory on the path suffices.
option(SOFTGL_COMPAT "Build and install the compatibility names (libOSMesa.so.8, libGL.so.1, ...)" ON)
set(SOFTGL_COMPAT_DIR "${CMAKE_INSTALL_LIBDIR}/softgl" CACHE STRING
    "Where the compat names are installed, relative to the prefix; ${CMAKE_INSTALL_LIBDIR} replaces Mesa's")
if(NOT SOFTGL_COMPAT)
  return()
endif()
if(IS_ABSOLUTE "${SOFTGL_COMPAT_DIR}")
  message(FATAL_ERROR "SOFTGL_COMPAT_DIR must be relative to the install prefix: ${SOFTGL_COMPAT_DIR}")
endif()
set(SOFTGL_COMPAT_SYSTEM OFF)
if(SOFTGL_COMPAT_DIR STREQUAL CMAKE_INSTALL_LIBDIR)
  set(SOFTGL_COMPAT_SYSTEM ON)
  message(WARNING "SOFTGL_COMPAT_DIR=${SOFTGL_COMPAT_DIR}: installing libOSMesa.so.8, libGL.so.1, "
                  "libGLU.so.1, libglut.so.3.12 and osmesa.pc/gl.pc/glu.pc/glut.pc into the library "
                  "directory itself replaces Mesa's (and glvnd's libGL, so GLX programs stop working)")
endif()

# name of the real file -> the names that point at it. The versions of the .so names are the
# ones Debian 12's Mesa 22.3, Mesa GLU 9.0 and freeglut 3.4 give their libraries, so a binary
# built against those finds these.
set(_real_softgl libsoftgl.so.${PROJECT_VERSION})
set(_real_glu libsoftgl-glu.so.${PROJECT_VERSION})
set(_real_glut libsoftgl-glut.so.${PROJECT_VERSION})
set(_names_softgl libOSMesa.so.8 libOSMesa.so.6 libOSMesa.so libGL.so.1 libGL.so libsoftgl.so.0)
set(_names_glu libGLU.so.1 libGLU.so libsoftgl-glu.so.0)
set(_names_glut libglut.so.3.12 libglut.so.3 libglut.so libsoftgl-glut.so.0)
set(_libs softgl glu)
set(_compat_deps softgl softgl_glu)
if(TARGET softgl_glut)
  list(APPEND _libs glut)
  list(APPEND _compat_deps softgl_glut)
endif()

# _sgl_compat_links(DIR TO_LIBDIR SKIP_SONAMES): the symlinks in DIR, made at configure time
# (dangling until the libraries are built; install(DIRECTORY) copies symlinks as symlinks).
# TO_LIBDIR is the way from DIR to the real files ("../", or "" when DIR is the libdir).
function(_sgl_compat_links dir rel skip_sonames)
  file(MAKE_DIRECTORY ${dir})
  foreach(l IN LISTS _libs)
    foreach(n IN LISTS _names_${l})
      if(skip_sonames AND n MATCHES "^libsoftgl")
        continue() # install(TARGETS) already put the SONAME link beside the real file
      endif()
      file(REMOVE ${dir}/${n})
      file(CREATE_LINK ${rel}${_real_${l}} ${dir}/${n} SYMBOLIC)
    endforeach()
  endforeach()
endfunction()

# (name; description; version; libs; Requires line) of each .pc file. Versions are those of the
# Debian 12 files the programs were written against (osmesa.pc 8.0.0 from Mesa, gl.pc 1.2 from
# glvnd, glu.pc 9.0.2 from Mesa GLU, glut.pc 3.4.0 from freeglut), so a version check such as
# meson's dependency('osmesa', version: '>=8') passes.
set(_pc_list osmesa gl glu)
set(_pc_osmesa "osmesa;softgl as Mesa's off-screen rendering library;8.0.0;-lOSMesa;")
set(_pc_gl "gl;softgl as the OpenGL library (gl* entry points, no GLX windows);1.2;-lGL;")
set(_pc_glu "glu;softgl-glu as the OpenGL Utility Library;9.0.2;-lGLU;Requires.private: gl\n")
if(TARGET softgl_glut)
  list(APPEND _pc_list glut)
  set(_pc_glut "glut;softgl-glut as freeglut;3.4.0;-lglut;Requires.private: glu gl\n")
endif()
function(_sgl_compat_pc out_dir prefix libdir includedir rpath)
  file(MAKE_DIRECTORY ${out_dir})
  set(PC_PREFIX ${prefix})
  set(PC_LIBDIR ${libdir})
  set(PC_INCLUDEDIR ${includedir})
  set(PC_RPATH ${rpath})
  foreach(pc IN LISTS _pc_list)
    list(GET _pc_${pc} 0 PC_NAME)
    list(GET _pc_${pc} 1 PC_DESCRIPTION)
    list(GET _pc_${pc} 2 PC_VERSION)
    list(GET _pc_${pc} 3 PC_LIBS)
    list(GET _pc_${pc} 4 PC_REQUIRES)
    string(REPLACE "\\n" "\n" PC_REQUIRES "${PC_REQUIRES}")
    configure_file(${PROJECT_SOURCE_DIR}/cmake/compat.pc.in ${out_dir}/${pc}.pc @ONLY)
  endforeach()
endfunction()

# ---- build tree: build/compat with build/compat/pkgconfig (an rpath to build/compat, so a
# program built with PKG_CONFIG_PATH=build/compat/pkgconfig runs in place) and build/softgl-run.
set(SOFTGL_COMPAT_BUILD_DIR ${CMAKE_BINARY_DIR}/compat)
_sgl_compat_links(${SOFTGL_COMPAT_BUILD_DIR} "../" OFF)
_sgl_compat_pc(${SOFTGL_COMPAT_BUILD_DIR}/pkgconfig ${CMAKE_BINARY_DIR} ${SOFTGL_COMPAT_BUILD_DIR}
               ${SOFTGL_INCLUDE_DIR} "-Wl,-rpath,${SOFTGL_COMPAT_BUILD_DIR} ")
set(RUN_COMPAT_DIR "'${SOFTGL_COMPAT_BUILD_DIR}'")
configure_file(${PROJECT_SOURCE_DIR}/tools/softgl-run/softgl-run.in ${CMAKE_BINARY_DIR}/softgl-run
               @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
               GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# `cmake --build build --target softgl_compat` builds exactly what the links point at.
add_custom_target(softgl_compat ALL DEPENDS ${_compat_deps})

# ---- install component `compat`: the libraries themselves (so the component alone is
# complete), the links in ${SOFTGL_COMPAT_DIR}, its pkgconfig directory and bin/softgl-run.
# Everything is located relative to itself, so `cmake --install --prefix DIR` works for any DIR.
set(_stage ${CMAKE_BINARY_DIR}/install/compat)
file(RELATIVE_PATH _to_libdir ${CMAKE_INSTALL_PREFIX}/${SOFTGL_COMPAT_DIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
string(REGEX REPLACE "/$" "" _to_libdir "${_to_libdir}")
if(_to_libdir)
  set(_to_libdir "${_to_libdir}/")
endif()
file(REMOVE_RECURSE ${_stage})
_sgl_compat_links(${_stage}/lib "${_to_libdir}" ${SOFTGL_COMPAT_SYSTEM})
file(RELATIVE_PATH _pc_up ${CMAKE_INSTALL_PREFIX}/${SOFTGL_COMPAT_DIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" _pc_up "${_pc_up}")
_sgl_compat_pc(${_stage}/pkgconfig "\${pcfiledir}/${_pc_up}" "\${prefix}/${SOFTGL_COMPAT_DIR}"
               "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}" "")
file(RELATIVE_PATH _run_rel ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${SOFTGL_COMPAT_DIR})
set(RUN_COMPAT_DIR "\"$here/${_run_rel}\"")
configure_file(${PROJECT_SOURCE_DIR}/tools/softgl-run/softgl-run.in ${_stage}/softgl-run @ONLY)

install(TARGETS ${_compat_deps} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT compat
        NAMELINK_SKIP)
install(DIRECTORY ${_stage}/lib/ DESTINATION ${SOFTGL_COMPAT_DIR} COMPONENT compat)
install(DIRECTORY ${_stage}/pkgconfig/ DESTINATION ${SOFTGL_COMPAT_DIR}/pkgconfig COMPONENT compat)
install(PROGRAMS ${_stage}/softgl-run DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT compat)
# The headers the .pc files point at.
install(FILES ${SOFTGL_INCLUDE_DIR}/GL/gl.h ${SOFTGL_INCLUDE_DIR}/GL/osmesa.h ${SOFTGL_INCLUDE_DIR}/GL/glu.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL COMPONENT compat)
if(EXISTS ${SOFTGL_INCLUDE_DIR}/GL/glext.h)
  install(FILES ${SOFTGL_INCLUDE_DIR}/GL/glext.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL COMPONENT compat)
endif()
if(TARGET softgl_glut)
  install(FILES ${SOFTGL_INCLUDE_DIR}/GL/glut.h ${SOFTGL_INCLUDE_DIR}/GL/freeglut.h
          ${SOFTGL_INCLUDE_DIR}/GL/freeglut_std.h ${SOFTGL_INCLUDE_DIR}/GL/freeglut_ext.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL COMPONENT compat)
endif()
