#!/bin/sh
# check_header.sh - softgl's GL/glu.h against Mesa's GLU 9.0 header.
#
# usage: check_header.sh OUR_INCLUDE_DIR SYSTEM_INCLUDE_DIR CC WORK_DIR
#
# 1. Every GLU_* macro of our header has Mesa's value (a generated program prints them, built
#    once with each header), and our header defines every GLU_* name Mesa's defines.
# 2. Every glu* function Mesa declares is declared by us, and no other; one translation unit
#    reading both headers compiles (C rejects a conflicting redeclaration), which proves the
#    prototypes compatible.
# 3. Our header compiles cleanly alone as C11 and C++11 (-Wall -Wextra -Werror -pedantic).
# Exit 0 pass, 1 failure, 77 when Mesa's glu.h is absent.
set -u
ours=$1 sys=$2 cc=$3 work=$4
[ -f "$sys/GL/glu.h" ] || { echo "SKIP: $sys/GL/glu.h not found"; exit 77; }
mkdir -p "$work" || exit 1

sed -n -E 's/^#define (GLU_[A-Za-z0-9_]+)[[:space:]]+[^[:space:]].*$/\1/p' "$ours/GL/glu.h" |
    LC_ALL=C sort -u >"$work/ours_names.txt"
grep -hoE '^#define GLU_[A-Za-z0-9_]+[[:space:]]+[^[:space:]]' "$sys/GL/glu.h" |
    sed -E 's/^#define (GLU_[A-Za-z0-9_]+).*/\1/' | LC_ALL=C sort -u >"$work/mesa_names.txt"
LC_ALL=C comm -3 "$work/ours_names.txt" "$work/mesa_names.txt" >"$work/name_diff.txt"
if [ -s "$work/name_diff.txt" ]; then
    echo "FAIL: GLU_* names defined by only one header (left: softgl, right: Mesa):"
    cat "$work/name_diff.txt"
    exit 1
fi
{
    echo '#include <stdio.h>'
    echo '#include <GL/glu.h>'
    echo 'int main(void) {'
    while read -r n; do
        printf '    printf("%s %%.17g\\n", (double)(%s));\n' "$n" "$n"
    done <"$work/ours_names.txt"
    echo '    return 0;'
    echo '}'
} >"$work/values.c"
"$cc" -std=c11 -I"$ours" -o "$work/values_ours" "$work/values.c" || exit 1
"$cc" -std=c11 -I"$sys" -o "$work/values_mesa" "$work/values.c" || exit 1
"$work/values_ours" >"$work/ours.txt" && "$work/values_mesa" >"$work/mesa.txt" || exit 1
if ! cmp -s "$work/ours.txt" "$work/mesa.txt"; then
    echo "FAIL: values differ (< softgl, > Mesa):"
    diff "$work/ours.txt" "$work/mesa.txt"
    exit 1
fi
echo "$(wc -l <"$work/ours.txt" | tr -d ' ') GLU_* values equal Mesa's"

grep -hoE '\bglu[A-Z][A-Za-z0-9]*[[:space:]]*\(' "$ours/GL/glu.h" | tr -d ' (' | LC_ALL=C sort -u >"$work/ours_f.txt"
grep -hoE '\bglu[A-Z][A-Za-z0-9]*[[:space:]]*\(' "$sys/GL/glu.h" | tr -d ' (' | LC_ALL=C sort -u >"$work/mesa_f.txt"
if ! cmp -s "$work/ours_f.txt" "$work/mesa_f.txt"; then
    echo "FAIL: functions declared by only one header (left: softgl, right: Mesa):"
    LC_ALL=C comm -3 "$work/ours_f.txt" "$work/mesa_f.txt"
    exit 1
fi
printf '#include "GL/glu.h"\n#include <GL/glu.h>\nint glu_header_check;\n' >"$work/sig.c"
# "quoted" finds ours, <angled> Mesa's; both use Mesa's gl.h, so only GLU's prototypes differ.
"$cc" -std=c11 -w -iquote "$ours" -I"$sys" -c "$work/sig.c" -o "$work/sig.o" || {
    echo "FAIL: a glu* prototype conflicts with Mesa's"; exit 1; }
echo "$(wc -l <"$work/ours_f.txt" | tr -d ' ') glu* prototypes compatible with Mesa's"

printf '#include <GL/glu.h>\n#ifndef SOFTGL_GLU_H\n#error not softgl glu.h\n#endif\nint glu_header_compiles;\n' >"$work/alone.c"
"$cc" -std=c11 -Wall -Wextra -Werror -pedantic -Wstrict-prototypes -I"$ours" -c "$work/alone.c" -o "$work/alone.o" || exit 1
for cxx in c++ g++ clang++; do
    if command -v "$cxx" >/dev/null 2>&1; then
        "$cxx" -x c++ -std=c++11 -Wall -Wextra -Werror -pedantic -I"$ours" -c "$work/alone.c" -o "$work/alone_cxx.o" || exit 1
        echo "compiles as C11 and C++11 ($cxx)"
        break
    fi
done
echo "PASS"
exit 0
