#!/bin/sh
# headless_test.sh DEMO ARGS PNGTOOL SRCDIR WORKDIR STATE - the headless backend: N frames of the right
# size and content, scripted keys and clicks applied one per frame before its display, timers on
# the virtual clock (the callback log must match headless_demo.expected exactly), bit-identical reruns,
# glutLeaveMainLoop from a key, GLUT's command-line options, and the environment checked.
set -u
export LC_ALL=C
demo=$1 args=$2 png=$3 src=$4 work=$5 state=$6
rm -rf "$work" && mkdir -p "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
pixel() { # file x y expected-rgb (x, y from the top left)
    got=$("$png" pixel "$1" "$2" "$3") || { fail "$1: cannot read pixel"; return; }
    [ "$got" = "$4" ] || fail "$1 pixel ($2,$3) is '$got', expected '$4'"
}

keys="r,right,move:7:9,shift+g,click:5:5,up"
for run in a b; do
    mkdir -p "$work/$run"
    SOFTGL_GLUT_OUTPUT="$work/$run/f%03d.png" SOFTGL_GLUT_FRAMES=6 SOFTGL_GLUT_KEYS="$keys" \
        "$demo" 10 >"$work/$run/log" 2>"$work/$run/err"
    rc=$?
    [ $rc = 0 ] || fail "run $run exited $rc: $(cat "$work/$run/err")"
done
n=$(ls "$work/a" | grep -c '^f00[0-9].png$')
[ "$n" = 6 ] || fail "expected 6 frames f000..f005.png, found $n"
[ -s "$work/a/err" ] && fail "stderr not empty: $(cat "$work/a/err")"
diff -u "$src/headless_demo.expected" "$work/a/log" || fail "callback log differs from headless_demo.expected"
for f in f000 f001 f002 f003 f004 f005; do
    cmp -s "$work/a/$f.png" "$work/b/$f.png" || fail "$f.png differs between two identical runs"
done
[ "$("$png" size "$work/a/f000.png")" = "160 120" ] || fail "frame size is not 160x120"
# frame 0: key r came first: red background, square at (4,4) tenths, magenta top-left marker
pixel "$work/a/f000.png" 2 2 "255 0 255"
pixel "$work/a/f000.png" 150 10 "255 0 0"
pixel "$work/a/f000.png" 70 59 "255 255 255"
pixel "$work/a/f000.png" 2 118 "255 255 0"
pixel "$work/a/f000.png" 12 118 "255 0 0"
# frame 1: right arrow moved the square one tenth right
pixel "$work/a/f001.png" 70 59 "255 0 0"
pixel "$work/a/f001.png" 100 59 "255 255 255"
# frame 4: one click lengthened the bar to 16 pixels
pixel "$work/a/f004.png" 12 118 "255 255 0"
pixel "$work/a/f004.png" 17 118 "255 0 0"
# frame 5: up arrow moved it one tenth up
pixel "$work/a/f005.png" 100 49 "255 255 255"
pixel "$work/a/f005.png" 100 70 "255 0 0"

# a single-buffered window writes a frame at the end of each display: the same frames
mkdir -p "$work/single"
SOFTGL_GLUT_OUTPUT="$work/single/f%03d.png" SOFTGL_GLUT_FRAMES=6 SOFTGL_GLUT_KEYS="$keys" \
    "$demo" 10 160 120 single >/dev/null 2>&1 || fail "single-buffered run failed"
for f in f000 f001 f002 f003 f004 f005; do
    cmp -s "$work/a/$f.png" "$work/single/$f.png" || fail "single-buffered $f.png differs"
done

# default: one frame; the size comes from glutInitWindowSize
mkdir -p "$work/one"
SOFTGL_GLUT_OUTPUT="$work/one/frame.png" "$demo" 0 64 48 >/dev/null 2>&1 || fail "single frame run failed"
[ "$(ls "$work/one")" = "frame.png" ] || fail "default run did not write exactly frame.png"
[ "$("$png" size "$work/one/frame.png")" = "64 48" ] || fail "frame.png is not 64x48"

# q leaves the main loop before any frame: exit 0, no file, and glutMainLoop returned
mkdir -p "$work/quit"
SOFTGL_GLUT_OUTPUT="$work/quit/f%d.png" SOFTGL_GLUT_FRAMES=10 SOFTGL_GLUT_KEYS="q" "$demo" \
    >"$work/quit/log" 2>&1 || fail "quit run failed"
grep -q "main loop returned" "$work/quit/log" || fail "glutMainLoop did not return after q"
ls "$work/quit" | grep -q png && fail "frames written after q"

# modifiers and key names: ctrl+a is control code 1, alt+x keeps x; f5 is a special key; esc quits
mkdir -p "$work/mods"
SOFTGL_GLUT_OUTPUT="$work/mods/f%d.png" SOFTGL_GLUT_FRAMES=9 SOFTGL_GLUT_KEYS="ctrl+a,alt+x,f5,none,space,esc" \
    "$demo" >"$work/mods/log" 2>&1 || fail "modifier run failed"
for line in "key 1 mods 2" "key 120 mods 4" "special 5" "key 32 mods 0" "key 27 mods 0" "main loop returned"; do
    grep -qx "$line" "$work/mods/log" || fail "modifier run: no '$line' in the log"
done
[ "$(ls "$work/mods" | grep -c png)" = 5 ] || fail "esc at step 5 should leave 5 frames"

# bad settings: one clear line, exit 1
check_bad() { # what env...
    what=$1
    shift
    env "$@" "$demo" >"$work/bad.out" 2>"$work/bad.err"
    rc=$?
    [ $rc = 1 ] || fail "$what: exit $rc, expected 1"
    grep -q "$what" "$work/bad.err" || fail "$what: message is '$(cat "$work/bad.err")'"
}
check_bad SOFTGL_GLUT_KEYS SOFTGL_GLUT_OUTPUT="$work/x%d.png" SOFTGL_GLUT_KEYS="w,bogus"
check_bad SOFTGL_GLUT_FRAMES SOFTGL_GLUT_OUTPUT="$work/x%d.png" SOFTGL_GLUT_FRAMES=0
check_bad SOFTGL_GLUT_OUTPUT SOFTGL_GLUT_OUTPUT="$work/x%s.png"

# command line: GLUT's options leave argv, -geometry sets the initial size and position
SOFTGL_GLUT_OUTPUT="$work/args%d.png" "$args" -geometry 200x100+10+20 foo -iconic -display :5 \
    bar -gldebug -direct -sync >"$work/args.log" 2>"$work/args.err" || fail "glut_args failed"
grep -q "unknown query" "$work/args.err" || fail "no warning for an unknown glutGet query"
diff -u "$src/glut_args.expected" "$work/args.log" || fail "glut_args output differs from glut_args.expected"
# negative offsets count from the right and bottom of the (headless 1024x768) screen
SOFTGL_GLUT_OUTPUT="$work/args%d.png" "$args" -geometry 100x50-10-20 >"$work/args2.log" 2>&1 ||
    fail "glut_args -geometry 100x50-10-20 failed"
grep -qx "init 914 698 100 50 mode 16" "$work/args2.log" || fail "-geometry 100x50-10-20: $(grep init "$work/args2.log")"
SOFTGL_GLUT_OUTPUT="$work/args%d.png" "$args" -geometry 12x >"$work/args3.log" 2>&1 ||
    fail "glut_args -geometry 12x failed"
grep -q "malformed -geometry" "$work/args3.log" || fail "no warning for a malformed -geometry"
grep -qx "init -1 -1 300 300 mode 16" "$work/args3.log" || fail "a malformed -geometry changed the settings"
SOFTGL_GLUT_OUTPUT="$work/args%d.png" "$args" -display >"$work/args4.log" 2>&1
[ $? = 1 ] && grep -q "display must be followed" "$work/args4.log" || fail "-display without a name: $(cat "$work/args4.log")"

# menus, two windows, window requests, timer order, 0 ms timers, idle (glut_state.c)
mkdir -p "$work/state"
(cd "$work/state" && SOFTGL_GLUT_OUTPUT="s%d.png" SOFTGL_GLUT_FRAMES=9 "$state" >log 2>err) ||
    fail "glut_state failed: $(cat "$work/state/err")"
diff -u "$src/glut_state.expected" "$work/state/log" || fail "glut_state output differs from glut_state.expected"
[ "$(cd "$work/state" && echo *.png)" = "s0-w2.png s0.png s1-w2.png s1.png s2-w2.png s2.png s3-w2.png s3.png s4-w2.png" ] ||
    fail "glut_state frames: $(cd "$work/state" && echo *.png)"
[ "$("$png" size "$work/state/s3.png")" = "1024 768" ] || fail "full-screen frame is not the headless screen size"
pixel "$work/state/s0-w2.png" 1 1 "0 255 0"
pixel "$work/state/s0.png" 1 1 "0 0 255"

[ $fails = 0 ] && echo "headless: all checks passed"
[ $fails = 0 ]
