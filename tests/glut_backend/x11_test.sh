#!/bin/sh
# x11_test.sh DEMO PNGTOOL XCLOSE WORKDIR [DEMO_FREEGLUT FONTS_FREEGLUT] - the X11 backend in a real
# window on a private Xvfb server: the window opens and shows the frame, a synthesized key press
# (xdotool, through XTEST), a click and a resize (xdotool windowsize) reach the callbacks, and
# screenshots (xwd) equal the headless frames of the same state, with MIT-SHM and without; with
# freeglut + Mesa installed, the same program under freeglut gives the same screenshots. Last,
# the window manager's close button (WM_DELETE_WINDOW, sent by xclose) ends the main loop.
# Exit 77 (skipped) only when Xvfb, xdotool or xwd is not installed.
set -u
demo=$1 png=$2 xclose=$3 work=$4 fg_demo=${5:-}
for t in Xvfb xdotool xwd; do
    command -v $t >/dev/null 2>&1 || { echo "SKIP: $t is not installed (Debian: xvfb xdotool x11-apps)"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# a private server on a free display number (Xvfb picks it and writes it to fd 3)
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
i=0
while [ ! -s "$work/display" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ -s "$work/display" ] || { echo "FAIL: Xvfb did not start: $(cat "$work/xvfb.log")"; exit 1; }
DISPLAY=:$(cat "$work/display")
export DISPLAY
unset SOFTGL_GLUT_OUTPUT SOFTGL_GLUT_FRAMES SOFTGL_GLUT_KEYS

# headless references: the initial frame, and the frame after r, Right, a click at (10,10) and a
# resize to 200x150 (the demo draws from its state and size only)
SOFTGL_GLUT_OUTPUT="$work/ref0.png" "$demo" 0 >/dev/null 2>&1 || fail "headless reference 0"
SOFTGL_GLUT_OUTPUT="$work/keys%d.png" SOFTGL_GLUT_FRAMES=4 SOFTGL_GLUT_KEYS="r,right,click:10:10" \
    "$demo" 0 200 150 >/dev/null 2>&1 || fail "headless reference 1"
mv "$work/keys3.png" "$work/ref_after.png"

# screenshot WINDOW NAME REF: poll until the window shows REF (up to 5 s)
shot_until() {
    i=0
    while [ $i -lt 50 ]; do
        xwd -id "$1" -silent >"$work/$2.xwd" 2>/dev/null && "$png" xwd2png "$work/$2.xwd" "$work/$2.png" &&
            "$png" same "$work/$2.png" "$3" >"$work/$2.diff" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    fail "$2: the window never showed $3: $(cat "$work/$2.diff" 2>/dev/null)"
    return 1
}

# run PROGRAM LABEL [env...]: the whole interaction
run() {
    prog=$1 label=$2
    shift 2
    env "$@" "$prog" 3 >"$work/$label.log" 2>"$work/$label.err" &
    pid=$!
    wid=$(timeout 10 xdotool search --sync --onlyvisible --name '^glut_demo$' 2>/dev/null | head -n 1)
    if [ -z "$wid" ]; then
        fail "$label: no window appeared ($(cat "$work/$label.err"))"
        kill $pid 2>/dev/null
        return
    fi
    shot_until "$wid" "$label-initial" "$work/ref0.png"
    xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
    xdotool key r
    xdotool key Right
    xdotool mousemove --window "$wid" 10 10 click 1
    xdotool click 4
    xdotool mousemove --window "$wid" 20 30
    xdotool windowsize --sync "$wid" 200 150 2>/dev/null || xdotool windowsize "$wid" 200 150
    shot_until "$wid" "$label-after" "$work/ref_after.png"
    xdotool key q
    i=0
    while kill -0 $pid 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    if kill -0 $pid 2>/dev/null; then
        fail "$label: still running after q"
        kill $pid
    fi
    wait $pid
    rc=$?
    [ $rc = 0 ] || fail "$label: exit $rc ($(cat "$work/$label.err"))"
    for line in "reshape 160 120" "key 114 mods 0" "key up 114" "special 102" "mouse 0 down 10 10" \
        "mouse 0 up 10 10" "mouse 3 down 10 10" "mouse 3 up 10 10" "passive 20 30" "reshape 200 150" "display 200x150" "visibility 1" "timer 3 at" \
        "main loop returned"; do
        grep -q "^$line" "$work/$label.log" || fail "$label: no '$line' in the callback log"
    done
    echo "$label: $(grep -c . "$work/$label.log") callbacks logged, screenshots match"
}

run "$demo" softgl
run "$demo" softgl-noshm SOFTGL_GLUT_NO_SHM=1
if [ -n "$fg_demo" ]; then
    run "$fg_demo" freeglut
else
    echo "note: freeglut not installed, no comparison with freeglut + Mesa"
fi
# close: the demo asks glutMainLoop to return on a window close (GLUT_ACTION_GLUTMAINLOOP_RETURNS)
"$demo" 0 >"$work/close.log" 2>"$work/close.err" &
pid=$!
wid=$(timeout 10 xdotool search --sync --onlyvisible --name '^glut_demo$' 2>/dev/null | head -n 1)
if [ -n "$wid" ]; then
    "$xclose" "$wid" || fail "xclose failed"
    i=0
    while kill -0 $pid 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    kill -0 $pid 2>/dev/null && { fail "close: still running after WM_DELETE_WINDOW"; kill $pid; }
    wait $pid || fail "close: exit status $? ($(cat "$work/close.err"))"
    grep -q "main loop returned" "$work/close.log" || fail "close: glutMainLoop did not return"
else
    fail "close: no window appeared"
    kill $pid 2>/dev/null
fi
[ $fails = 0 ] && echo "x11: all checks passed"
[ $fails = 0 ]
