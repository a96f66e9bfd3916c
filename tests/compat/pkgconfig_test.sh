#!/bin/sh
# pkgconfig_test.sh BUILD SRC WORK - the same unmodified program rebuilt with
# `pkg-config osmesa gl` against softgl's compat .pc files (PKG_CONFIG_PATH=BUILD/compat/pkgconfig):
# softgl's headers, the compat names, an rpath to the build tree's compat directory, so it runs
# with no LD_LIBRARY_PATH; compared with its Mesa build.
build=$1 src=$2 work=$3 name=pkgconfig
. "$src/common.sh"
pc=$build/compat/pkgconfig
test "$(PKG_CONFIG_PATH=$pc pkg-config --modversion osmesa)" = 8.0.0 || fail "osmesa.pc's version is not Mesa's 8.0.0"
test "$(PKG_CONFIG_PATH=$pc pkg-config --variable=libdir gl)" = "$build/compat" || fail "gl.pc is not the compat one"
flags=$(PKG_CONFIG_PATH=$pc pkg-config --cflags --libs osmesa gl libpng) || fail "pkg-config osmesa gl"
echo "flags: $flags"
cc -std=c11 -I"$src" "$src/osmesa_client.c" $flags -lm -o "$work/client_softgl" || fail "cannot build against the compat .pc files"
# -lOSMesa -lGL, both links to one file, record that file's SONAME once
test "$(objdump -p "$work/client_softgl" | grep -c 'NEEDED *libsoftgl.so.0')" = 1 || fail "DT_NEEDED is not libsoftgl.so.0"
if objdump -p "$work/client_softgl" | grep -q 'NEEDED *lib\(OSMesa\|GL\)\.'; then fail "linked to Mesa's names"; fi
mesa=$(env -u PKG_CONFIG_PATH pkg-config --cflags --libs osmesa libpng) || fail "no system osmesa.pc"
cc -std=c11 -I"$src" "$src/osmesa_client.c" $mesa -lm -o "$work/client_mesa" || fail "cannot build against Mesa"
reference "$work/client_mesa"
candidate env -u LD_LIBRARY_PATH "$work/client_softgl"
compare
