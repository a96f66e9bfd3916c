#!/bin/sh
# pyopengl_test.sh BUILD SRC WORK - PyOpenGL (Debian python3-opengl, /usr/bin/python3 with its
# numpy) with PYOPENGL_PLATFORM=osmesa: pyopengl_scene.py once on Mesa's system-wide
# libOSMesa.so and once through softgl-run, which must win over it (ctypes' dlopen honours
# LD_LIBRARY_PATH). Exit 77 when python3-opengl or python3-numpy is missing.
build=$1 src=$2 work=$3 name=pyopengl
. "$src/common.sh"
py=/usr/bin/python3
"$py" -c 'import OpenGL, numpy' 2>/dev/null ||
    { echo "SKIP: /usr/bin/python3 lacks PyOpenGL or numpy (Debian: python3-opengl python3-numpy)"; exit 77; }
export PYOPENGL_PLATFORM=osmesa
reference "$py" "$src/pyopengl_scene.py"
candidate "$softgl_run" "$py" "$src/pyopengl_scene.py"
compare
