#!/bin/sh
# Installs the build into a scratch prefix, then builds a client with find_package(softgl) and
# one with the installed softgl.pc, and runs both; then the installed tools.
set -eu
build=$1 src=$2 out=$3
prefix="$out/prefix"
rm -rf "$prefix" "$out/consumer"
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/include/GL/gl.h" && test -f "$prefix/include/GL/osmesa.h"
ls "$prefix"/lib*/libsoftgl.so.0 "$prefix"/lib*/libsoftgl.a >/dev/null
cmake -S "$src/consumer" -B "$out/consumer" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$out/consumer" >/dev/null
LD_LIBRARY_PATH=$(echo "$prefix"/lib*) "$out/consumer/consumer"
pc=$(echo "$prefix"/lib*/pkgconfig)
flags=$(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs softgl)
inc=$(PKG_CONFIG_PATH="$pc" pkg-config --variable=includedir softgl)
test -f "$inc/GL/gl.h" || { echo "installed softgl.pc does not point at $prefix: $flags"; exit 1; }
cc -std=c11 "$src/client.c" $flags -o "$out/client_installed"
LD_LIBRARY_PATH=$(echo "$prefix"/lib*) "$out/client_installed"
# The installed tools run from the prefix without LD_LIBRARY_PATH (their RPATH finds the
# libraries beside them), and their man pages are installed.
if [ -x "$prefix/bin/softgl-render" ]; then
    "$prefix/bin/softgl-render" --showcase diffuse -o "$out/installed_showcase.png"
    test -s "$out/installed_showcase.png"
    test -f "$prefix/share/man/man1/softgl-render.1"
fi
if [ -x "$prefix/bin/softgl-view" ]; then
    "$prefix/bin/softgl-view" --help >/dev/null
    test -f "$prefix/share/man/man1/softgl-view.1"
fi
