#!/bin/sh
# header_test.sh INCLUDEDIR CC WORKDIR - softgl-glut's GLUT headers against freeglut's installed
# ones: every numeric GLUT_* macro has freeglut's value, and every function declared has
# freeglut's prototype (both redeclared after freeglut's headers: a conflict fails to compile).
# Exit 77 when freeglut's headers are not installed (Debian freeglut3-dev).
set -u
inc=$1 cc=$2 work=$3
sys=/usr/include/GL/freeglut.h
[ -f "$sys" ] || { echo "SKIP: $sys not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work" || exit 1
c="$work/check.c"
{
    echo "#include <$sys>"
    # values: "#define GLUT_NAME 0x..." lines (the font handles are addresses, checked by name)
    cat "$inc/GL/freeglut_std.h" "$inc/GL/freeglut_ext.h" |
        sed -n 's/^#define \(GLUT_[A-Z0-9_]*\) \(0x[0-9A-Fa-f]*\|[0-9][0-9]*\)$/_Static_assert(\1 == \2, "\1");/p'
    # prototypes: each FGAPI declaration (one line each) with the macros taken away
    cat "$inc/GL/freeglut_std.h" "$inc/GL/freeglut_ext.h" | grep '^FGAPI ' |
        sed 's/^FGAPI //; s/FGAPIENTRY //; s/^void \*glutBitmap/extern void *glutBitmap/; s/^void \*glutStroke/extern void *glutStroke/'
} >"$c"
n_values=$(grep -c _Static_assert "$c")
n_protos=$(grep -c '(' "$c")
[ "$n_values" -gt 200 ] || { echo "FAIL: only $n_values values extracted"; exit 1; }
"$cc" -std=c11 -Wall -Werror -fsyntax-only "$c" || { echo "FAIL: a value or prototype differs from freeglut's"; exit 1; }
# and a GLUT program compiles against both header sets, as C (and as C++ when there is c++)
for dir in "$inc" /usr/include; do
    "$cc" -x c -std=c11 -Wall -Wextra -Werror -fsyntax-only -I"$dir" "$(dirname "$0")/glut_demo.c" \
        2>"$work/err" || { echo "FAIL: glut_demo.c does not compile against $dir: $(cat "$work/err")"; exit 1; }
    if command -v c++ >/dev/null 2>&1; then
        c++ -x c++ -Wall -Wextra -Werror -fsyntax-only -I"$dir" "$(dirname "$0")/glut_demo.c" \
            2>"$work/err" || { echo "FAIL: glut_demo.c as C++ against $dir: $(cat "$work/err")"; exit 1; }
    fi
done
echo "headers: $n_values values and $((n_protos - n_values - 1)) prototypes agree with freeglut"
