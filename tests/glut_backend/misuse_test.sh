#!/bin/sh
# misuse_test.sh BAD WORKDIR - misuse gives one clear message and exit status 1, quickly: no
# crash, no hang (each case runs under a 20 s timeout).
set -u
bad=$1 work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect() { # case pattern env...
    what=$1 pattern=$2
    shift 2
    env "$@" timeout 20 "$bad" "$what" >"$work/$what.out" 2>"$work/$what.err"
    rc=$?
    [ $rc = 1 ] || fail "$what: exit $rc, expected 1 ($(cat "$work/$what.err"))"
    grep -q "$pattern" "$work/$what.err" || fail "$what: message '$(cat "$work/$what.err")' lacks '$pattern'"
    [ "$(wc -l <"$work/$what.err")" = 1 ] || fail "$what: expected one line, got: $(cat "$work/$what.err")"
    echo "$what: $(cat "$work/$what.err")"
}
out="SOFTGL_GLUT_OUTPUT=$work/f%d.png"
expect noloop "glutMainLoop called with no window" "$out"
expect noswap "without calling glutSwapBuffers" "$out" SOFTGL_GLUT_FRAMES=3
expect nowindow "glutPostRedisplay called with no current window" "$out"
expect noinit "glutCreateWindow called without first calling glutInit" "$out"
ls "$work" | grep -q png && fail "a misuse case wrote a frame"
# window mode without a display: the message names the display and the headless alternative
expect window "cannot open X display ':987'.*SOFTGL_GLUT_OUTPUT" -u SOFTGL_GLUT_OUTPUT DISPLAY=:987
expect window "DISPLAY is not set.*SOFTGL_GLUT_OUTPUT=frame%03d.png" -u SOFTGL_GLUT_OUTPUT -u DISPLAY
[ $fails = 0 ] && echo "misuse: all checks passed"
[ $fails = 0 ]
