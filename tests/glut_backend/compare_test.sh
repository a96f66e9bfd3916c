#!/bin/sh
# compare_test.sh SOFTGL_PROG FREEGLUT_PROG WORKDIR [ARGS...] - runs a GLUT program built against
# softgl-glut (headless) and the same source built against freeglut (on a private Xvfb, which
# freeglut's glutInit needs), both with ARGS (@DISPLAY@ stands for that server's name), and
# requires identical standard output. Exit 77 when freeglut or Xvfb is not installed.
set -u
ours=$1 theirs=${2:-} work=$3
shift 3
[ -n "$theirs" ] || { echo "SKIP: freeglut not installed (Debian: freeglut3-dev)"; exit 77; }
command -v Xvfb >/dev/null 2>&1 || { echo "SKIP: Xvfb is not installed (Debian: xvfb)"; exit 77; }
rm -rf "$work" && mkdir -p "$work" || exit 1
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
i=0
while [ ! -s "$work/display" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ -s "$work/display" ] || { echo "FAIL: Xvfb did not start: $(cat "$work/xvfb.log")"; exit 1; }
dpy=:$(cat "$work/display")
# "$@" with @DISPLAY@ replaced, one argument at a time (arguments hold no spaces)
args=""
for a in "$@"; do
    [ "$a" = "@DISPLAY@" ] && a=$dpy
    args="$args $a"
done
# shellcheck disable=SC2086 # split on purpose
SOFTGL_GLUT_OUTPUT="$work/unused.png" "$ours" $args >"$work/softgl.txt" 2>"$work/softgl.err" ||
    { echo "FAIL: $ours: $(cat "$work/softgl.err")"; exit 1; }
# shellcheck disable=SC2086
DISPLAY=$dpy timeout 30 "$theirs" $args >"$work/freeglut.txt" 2>"$work/freeglut.err" ||
    { echo "FAIL: $theirs: $(cat "$work/freeglut.err")"; exit 1; }
diff -u "$work/freeglut.txt" "$work/softgl.txt" || { echo "FAIL: output differs from freeglut's"; exit 1; }
echo "same output as freeglut ($(wc -l <"$work/softgl.txt") lines)"
