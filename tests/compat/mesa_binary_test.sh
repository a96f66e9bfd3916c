#!/bin/sh
# mesa_binary_test.sh BUILD SRC WORK - a program built the usual way against Mesa (the system
# osmesa.pc, whatever PKG_CONFIG_PATH says), run unchanged: on Mesa, then with softgl-run, which
# must give it softgl; softgl-run --which must show libOSMesa.so.8 resolving to libsoftgl.
build=$1 src=$2 work=$3 name=mesa_binary
. "$src/common.sh"
flags=$(env -u PKG_CONFIG_PATH pkg-config --cflags --libs osmesa libpng) || fail "no system osmesa.pc (Debian: libosmesa6-dev)"
cc -std=c11 -I"$src" "$src/osmesa_client.c" $flags -lm -o "$work/client" || fail "cannot build against Mesa"
objdump -p "$work/client" | grep -q 'NEEDED *libOSMesa.so.8' || fail "not linked against Mesa's libOSMesa.so.8"
reference "$work/client"
candidate "$softgl_run" "$work/client"
compare
"$softgl_run" --which "$work/client" "$work/which.png" >/dev/null 2>"$work/which.log" || fail "softgl-run --which failed"
cat "$work/which.log"
grep -q 'libOSMesa.so.8 -> .*/libsoftgl.so.0' "$work/which.log" || fail "softgl-run --which does not show softgl"
if grep -q 'libOSMesa.so.8.0.0\|libgallium' "$work/which.log"; then fail "Mesa was loaded as well"; fi
