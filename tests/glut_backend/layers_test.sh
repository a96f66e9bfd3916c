#!/bin/sh
# layers_test.sh SOFTGL_PROG FREEGLUT_PROG SRCDIR WORKDIR - glut_layers.c (colour maps, overlays,
# glutLayerGet, game mode on an RGBA window): softgl-glut's headless run must print
# glut_layers.expected exactly (stdout and stderr merged; the freeglut line each warning stands
# for is in that file's comments), and, when freeglut and Xvfb are installed, freeglut's run must
# print the same lines with a warning at the same places. Then each call alone before glutInit:
# it stops the program (status 1, "called without first calling glutInit") exactly when freeglut's
# does. FREEGLUT_PROG may be empty (freeglut not installed): the freeglut checks are skipped.
set -u
ours=$1 theirs=${2:-} src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
export SOFTGL_GLUT_OUTPUT="$work/unused.png" SOFTGL_GLUT_FRAMES=1
"$ours" >"$work/softgl.txt" 2>&1 || fail "glut_layers exited with status $?: $(cat "$work/softgl.txt")"
grep -v '^#' "$src/glut_layers.expected" >"$work/expected.txt"
diff -u "$work/expected.txt" "$work/softgl.txt" || fail "output differs from glut_layers.expected"
# softgl-glut, no window: the colour-map queries stop with "no current window" (freeglut crashes)
for c in glutSetColor glutGetColor; do
    GLUT_LAYERS_CALL=$c GLUT_LAYERS_NOWINDOW=1 "$ours" >"$work/nowin.txt" 2>&1
    st=$?
    [ $st = 1 ] && grep -q "^softgl-glut (glut_layers): $c" "$work/nowin.txt" ||
        fail "$c without a window: status $st, $(cat "$work/nowin.txt")"
done
calls="glutSetColor glutGetColor glutCopyColormap glutEstablishOverlay glutRemoveOverlay glutUseLayer
glutPostOverlayRedisplay glutPostWindowOverlayRedisplay glutShowOverlay glutHideOverlay
glutOverlayDisplayFunc glutLayerGet glutGameModeString glutEnterGameMode glutLeaveGameMode
glutGameModeGet"
for c in $calls; do
    GLUT_LAYERS_CALL=$c "$ours" >"$work/pre-$c.softgl" 2>&1
    echo "$c $?" >>"$work/preinit.softgl"
done
if [ -z "$theirs" ] || ! command -v Xvfb >/dev/null 2>&1; then
    echo "freeglut or Xvfb not installed: compared with glut_layers.expected only"
else
    Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
    xvfb=$!
    trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
    i=0
    while [ ! -s "$work/display" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
    [ -s "$work/display" ] || { echo "FAIL: Xvfb did not start: $(cat "$work/xvfb.log")"; exit 1; }
    export DISPLAY=:$(cat "$work/display")
    DISPLAY=$DISPLAY timeout 30 "$theirs" >"$work/freeglut.txt" 2>&1 ||
        fail "freeglut's glut_layers exited with status $?: $(cat "$work/freeglut.txt")"
    # the warnings' words differ (ours are our own): compare where they fall
    sed 's/^freeglut (.*): .*/WARNING/' "$work/freeglut.txt" >"$work/freeglut.cmp"
    sed 's/^softgl-glut (.*): warning: .*/WARNING/' "$work/softgl.txt" >"$work/softgl.cmp"
    diff -u "$work/freeglut.cmp" "$work/softgl.cmp" || fail "output differs from freeglut's"
    for c in $calls; do
        timeout 30 env GLUT_LAYERS_CALL=$c "$theirs" >"$work/pre-$c.freeglut" 2>&1
        echo "$c $?" >>"$work/preinit.freeglut"
    done
    diff -u "$work/preinit.freeglut" "$work/preinit.softgl" ||
        fail "calls before glutInit: exit statuses differ from freeglut's"
fi
for c in $calls; do
    case $(grep "^$c " "$work/preinit.softgl") in
    "$c 0") grep -qx returned "$work/pre-$c.softgl" || fail "$c before glutInit: $(cat "$work/pre-$c.softgl")" ;;
    "$c 1") grep -qx "softgl-glut (program): $c called without first calling glutInit" "$work/pre-$c.softgl" ||
            fail "$c before glutInit: $(cat "$work/pre-$c.softgl")" ;;
    *) fail "$c before glutInit: $(grep "^$c " "$work/preinit.softgl")" ;;
    esac
done
[ $fails = 0 ] && echo "layers: all checks passed"
[ $fails = 0 ]
