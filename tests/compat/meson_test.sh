#!/bin/sh
# meson_test.sh BUILD SRC WORK - `meson setup` of meson/meson.build with
# PKG_CONFIG_PATH=BUILD/compat/pkgconfig: dependency('osmesa', version: '>=8.0'), ('gl'), ('glu')
# resolve to the compat files, not the system's. Exit 77 when meson is not installed.
build=$1 src=$2 work=$3 name=meson
. "$src/common.sh"
command -v meson >/dev/null 2>&1 || { echo "SKIP: meson is not installed"; exit 77; }
PKG_CONFIG_PATH=$build/compat/pkgconfig meson setup "$work/b" "$src/meson" \
    -Dcompat_libdir="$build/compat" >"$work/meson.log" 2>&1 || { cat "$work/meson.log"; fail "meson setup"; }
grep 'from ' "$work/meson.log"
test "$(grep -c "from $build/compat" "$work/meson.log")" = 3 || fail "not every dependency came from the compat directory"
