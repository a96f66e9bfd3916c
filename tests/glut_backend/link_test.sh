#!/bin/sh
# link_test.sh LIBSOFTGL_GLUT SRCDIR WORKDIR - every function freeglut's installed headers declare
# (Debian freeglut3-dev's GL/freeglut_std.h and GL/freeglut_ext.h; Windows-only __glut* left out)
# is exported by libsoftgl-glut, so no program freeglut builds fails to link, except the ones
# link_waiting.txt names; a name there that is now exported fails too, so the list stays true.
# Exit 77 when freeglut's headers are not installed.
set -u
lib=$1 src=$2 work=$3
hdrs="/usr/include/GL/freeglut_std.h /usr/include/GL/freeglut_ext.h"
for h in $hdrs; do [ -f "$h" ] || { echo "SKIP: $h not installed"; exit 77; }; done
command -v nm >/dev/null 2>&1 || { echo "SKIP: nm not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work" || exit 1
# shellcheck disable=SC2086
cat $hdrs | grep -o 'FGAPIENTRY[ *]*glut[A-Za-z0-9_]*' | sed 's/.*[ *]//' | sort -u >"$work/declared"
[ "$(wc -l <"$work/declared")" -gt 150 ] || { echo "FAIL: only $(wc -l <"$work/declared") functions found in $hdrs"; exit 1; }
nm -D --defined-only "$lib" | awk '$2 == "T" { print $3 }' | sort -u >"$work/exported" ||
    { echo "FAIL: nm $lib"; exit 1; }
grep -v '^#' "$src/link_waiting.txt" | awk 'NF { print $1 }' | sort -u >"$work/waiting"
comm -23 "$work/declared" "$work/exported" >"$work/missing"
fails=0
new=$(comm -23 "$work/missing" "$work/waiting")
[ -z "$new" ] || { echo "FAIL: declared by freeglut, not exported by $lib:" $new; fails=1; }
done_now=$(comm -23 "$work/waiting" "$work/missing")
[ -z "$done_now" ] || { echo "FAIL: exported now, take out of link_waiting.txt:" $done_now; fails=1; }
[ $fails = 0 ] || exit 1
echo "link: $(($(wc -l <"$work/declared") - $(wc -l <"$work/missing"))) of $(wc -l <"$work/declared") freeglut functions exported, $(wc -l <"$work/missing") waiting (link_waiting.txt)"
