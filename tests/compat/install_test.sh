#!/bin/sh
# install_test.sh BUILD SRC WORK - `cmake --install BUILD --component compat` into a scratch
# prefix: the compat names under PREFIX/lib/softgl resolve to the installed libsoftgl, the
# installed softgl-run gives a Mesa-built program softgl, and the installed pkgconfig directory
# builds the unmodified client against the installed headers. Then the system-wide variant
# (-DSOFTGL_COMPAT_DIR=lib, configured only): the names sit beside the libraries themselves.
build=$1 src=$2 work=$3 name=install
. "$src/common.sh"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" --component compat >"$work/install.log" || fail "install"
libdir=$(cd "$prefix" && ls -d lib*/softgl | head -n 1)
[ -n "$libdir" ] || fail "no PREFIX/lib*/softgl"
libdir=$prefix/$libdir
for n in libOSMesa.so.8 libOSMesa.so.6 libOSMesa.so libGL.so.1 libGL.so libsoftgl.so.0; do
    [ "$(readlink -f "$libdir/$n")" = "$(readlink -f "$libdir/../libsoftgl.so.0")" ] ||
        fail "$n does not lead to the installed libsoftgl ($(readlink -f "$libdir/$n"))"
done
for n in libGLU.so.1 libGLU.so; do
    [ -e "$libdir/$n" ] && [ "$(readlink -f "$libdir/$n")" = "$(readlink -f "$libdir/../libsoftgl-glu.so.0")" ] || fail "$n"
done
if [ -e "$build/libsoftgl-glut.so.0" ]; then
    for n in libglut.so.3.12 libglut.so.3 libglut.so; do
        [ -e "$libdir/$n" ] && [ "$(readlink -f "$libdir/$n")" = "$(readlink -f "$libdir/../libsoftgl-glut.so.0")" ] || fail "$n"
    done
    [ -f "$libdir/pkgconfig/glut.pc" ] || fail "no glut.pc"
fi
for pc in osmesa gl glu; do [ -f "$libdir/pkgconfig/$pc.pc" ] || fail "no $pc.pc"; done
[ -x "$prefix/bin/softgl-run" ] || fail "no bin/softgl-run"
[ "$("$prefix/bin/softgl-run" --libdir)" -ef "$libdir" ] || fail "softgl-run --libdir is not $libdir"

# a Mesa-built program, run unchanged by the installed softgl-run
flags=$(env -u PKG_CONFIG_PATH pkg-config --cflags --libs osmesa libpng) || fail "no system osmesa.pc"
cc -std=c11 -I"$src" "$src/osmesa_client.c" $flags -lm -o "$work/client_mesa" || fail "cannot build against Mesa"
reference "$work/client_mesa"
candidate "$prefix/bin/softgl-run" "$work/client_mesa"
compare
# the installed .pc files locate themselves and point at the installed headers
flags=$(PKG_CONFIG_PATH=$libdir/pkgconfig pkg-config --cflags --libs osmesa gl libpng) || fail "installed osmesa.pc"
case $flags in *"$build/compat"* | *"$src"*) fail "installed .pc files point into the build or source tree: $flags" ;; esac
case $flags in *"$prefix/"*) ;; *) fail "installed .pc files do not point at $prefix: $flags" ;; esac
cc -std=c11 -I"$src" "$src/osmesa_client.c" $flags -lm -o "$work/client_installed" || fail "cannot build against the installed .pc files"
"$prefix/bin/softgl-run" "$work/client_installed" "$work/installed.png" | grep -q '^GL_RENDERER=softgl' || fail "installed build did not run on softgl"
"$imgcmp" "$work/reference.png" "$work/installed.png" || fail "installed build's image"

# the system-wide layout, from a configure of its own (nothing built)
cmake -S "$src/../.." -B "$work/system" -DCMAKE_INSTALL_LIBDIR=lib -DSOFTGL_COMPAT_DIR=lib \
    -DSOFTGL_TESTS=OFF -DSOFTGL_BENCH=OFF >"$work/system.log" 2>&1 || { cat "$work/system.log"; fail "configure with SOFTGL_COMPAT_DIR=lib"; }
grep -q 'replaces Mesa' "$work/system.log" || fail "no warning that SOFTGL_COMPAT_DIR=lib replaces Mesa"
stage=$work/system/install/compat
real_name=$(basename "$(readlink "$build/compat/libOSMesa.so.8")")
[ "$(readlink "$stage/lib/libOSMesa.so.8")" = "$real_name" ] ||
    fail "system-wide libOSMesa.so.8 -> $(readlink "$stage/lib/libOSMesa.so.8")"
[ ! -e "$stage/lib/libsoftgl.so.0" ] && [ ! -L "$stage/lib/libsoftgl.so.0" ] || fail "system-wide layout would install libsoftgl.so.0 twice"
grep -q 'libdir=${prefix}/lib$' "$stage/pkgconfig/osmesa.pc" || fail "system-wide osmesa.pc: $(cat "$stage/pkgconfig/osmesa.pc")"
