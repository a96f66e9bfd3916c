#!/bin/sh
# package_test.sh BUILDDIR SRCDIR WORKDIR - a GLUT program builds unchanged with
# `cc prog.c $(pkg-config --cflags --libs softgl-glut)` from the build tree (runs in place through
# the rpath) and from a scratch install (cmake --install), and runs headless in both.
set -u
build=$1 src=$2 work=$3
command -v pkg-config >/dev/null 2>&1 || { echo "SKIP: pkg-config not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work" || exit 1
cc=${CC:-cc}
flags=$(PKG_CONFIG_PATH="$build" pkg-config --cflags --libs softgl-glut) ||
    { echo "FAIL: pkg-config does not know softgl-glut in $build"; exit 1; }
$cc "$src/glut_demo.c" $flags -o "$work/demo_build" || { echo "FAIL: build-tree compile ($flags)"; exit 1; }
SOFTGL_GLUT_OUTPUT="$work/build.png" "$work/demo_build" 0 >/dev/null ||
    { echo "FAIL: build-tree program did not run"; exit 1; }
[ -s "$work/build.png" ] || { echo "FAIL: build-tree program wrote no frame"; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 ||
    { echo "FAIL: cmake --install: $(tail -5 "$work/install.log")"; exit 1; }
pc=$(dirname "$(find "$work/prefix" -name softgl-glut.pc | head -n 1)")
for f in include/GL/glut.h include/GL/freeglut.h include/GL/freeglut_std.h include/GL/freeglut_ext.h; do
    [ -f "$work/prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
ls "$pc"/../libsoftgl-glut.so.0 "$pc"/../libsoftgl-glut.a >/dev/null ||
    { echo "FAIL: libraries not installed beside $pc"; exit 1; }
flags=$(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs softgl-glut) ||
    { echo "FAIL: installed softgl-glut.pc unusable"; exit 1; }
$cc "$src/glut_demo.c" $flags -o "$work/demo_installed" || { echo "FAIL: installed compile ($flags)"; exit 1; }
LD_LIBRARY_PATH="$pc/.." SOFTGL_GLUT_OUTPUT="$work/installed.png" "$work/demo_installed" 0 >/dev/null ||
    { echo "FAIL: installed program did not run"; exit 1; }
cmp -s "$work/build.png" "$work/installed.png" || { echo "FAIL: the two builds drew different frames"; exit 1; }
echo "package: build tree and install both build and run a GLUT program"
