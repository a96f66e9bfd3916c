#!/bin/sh
# package_test.sh - softgl-glu as a client sees it: a program built with the flags of
# `pkg-config --cflags --libs softgl-glu` for the build tree (no install), then, after
# `cmake --install` into a scratch prefix, with the installed softgl-glu.pc and through
# find_package(softgl) (target softgl::glu). Each build runs project.c, which fails on a wrong
# projection round trip.
# usage: package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 src=$2 out=$3
mkdir -p "$out"
flags=$(PKG_CONFIG_PATH="$build" pkg-config --cflags --libs softgl-glu)
echo "pkg-config softgl-glu (build tree): $flags"
cc -std=c11 -Wall -Wextra -Werror "$src/project.c" $flags -lm -o "$out/client_build_tree"
"$out/client_build_tree" >/dev/null

prefix="$out/prefix"
rm -rf "$prefix" "$out/consumer"
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/include/GL/glu.h"
ls "$prefix"/lib*/libsoftgl-glu.so.0 "$prefix"/lib*/libsoftgl-glu.a >/dev/null
pc=$(echo "$prefix"/lib*/pkgconfig)
flags=$(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs softgl-glu)
echo "pkg-config softgl-glu (installed): $flags"
inc=$(PKG_CONFIG_PATH="$pc" pkg-config --variable=includedir softgl-glu)
test -f "$inc/GL/glu.h" || { echo "installed softgl-glu.pc does not point at $prefix"; exit 1; }
cc -std=c11 "$src/project.c" $flags -lm -o "$out/client_installed"
LD_LIBRARY_PATH=$(echo "$prefix"/lib*) "$out/client_installed" >/dev/null

mkdir -p "$out/consumer_src"
cat >"$out/consumer_src/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.16)
project(glu_consumer C)
find_package(softgl REQUIRED)
add_executable(consumer "$src/project.c")
target_link_libraries(consumer PRIVATE softgl::glu softgl::softgl m)
CMAKE
cmake -S "$out/consumer_src" -B "$out/consumer" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$out/consumer" >/dev/null
LD_LIBRARY_PATH=$(echo "$prefix"/lib*) "$out/consumer/consumer" >/dev/null
echo "PASS"
