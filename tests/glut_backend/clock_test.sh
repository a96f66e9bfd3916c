#!/bin/sh
# clock_test.sh CLOCK PNGTOOL SRCDIR WORKDIR - the headless virtual clock (glut_clock.c): a display
# callback that draws triangles until GLUT_ELAPSED_TIME has moved 500 ms on must finish (each
# repeated query within one callback moves the clock 1 ms), print glut_clock.expected exactly and
# draw the same frames on two runs; a program reading the clock once per callback must see
# floor(k * 1000 / 60) ms at frame step k, as before repeated queries moved the clock.
set -u
export LC_ALL=C
clock=$1 png=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# Each run takes milliseconds; a clock that stands still within a frame step makes the waiting
# display callback loop forever, which `timeout` turns into a failure in 5 s.
limit=""
command -v timeout >/dev/null 2>&1 && limit="timeout 5"
run() { # dir args...
    dir=$1
    shift
    mkdir -p "$work/$dir"
    SOFTGL_GLUT_OUTPUT="$work/$dir/f%d.png" SOFTGL_GLUT_FRAMES=10 $limit "$clock" "$@" \
        >"$work/$dir/log" 2>"$work/$dir/err"
    rc=$?
    [ $rc = 124 ] && { echo "FAIL: $dir: still running after 5 s: GLUT_ELAPSED_TIME does not" \
        "advance within a frame step"; exit 1; }
    [ $rc = 0 ] || fail "$dir exited $rc: $(cat "$work/$dir/err")"
    [ -s "$work/$dir/err" ] && fail "$dir: stderr not empty: $(cat "$work/$dir/err")"
}

run a wait
run b wait
diff -u "$src/glut_clock.expected" "$work/a/log" || fail "waiting run differs from glut_clock.expected"
cmp -s "$work/a/log" "$work/b/log" || fail "the two waiting runs printed different logs"
for k in 0 1 2 3 4 5 6 7 8 9; do
    cmp -s "$work/a/f$k.png" "$work/b/f$k.png" || fail "f$k.png differs between two identical runs"
done
pixel() { # file x y expected-rgb (x, y from the top left)
    got=$("$png" pixel "$1" "$2" "$3") || { fail "$1: cannot read pixel"; return; }
    [ "$got" = "$4" ] || fail "$1 pixel ($2,$3) is '$got', expected '$4'"
}
# step 3 drew triangles 0..498: 498 in cell (23, 19) of 5x5 cells, none in (24, 19)
pixel "$work/a/f3.png" 1 98 "255 0 0"
pixel "$work/a/f3.png" 116 3 "255 0 0"
pixel "$work/a/f3.png" 121 3 "0 0 255"
pixel "$work/a/f4.png" 1 98 "0 0 255"

# one reading per callback: the clock of frame step k, computed here the obvious way; timers 1
# (armed for 100 ms before the loop) and 2 (50 ms after step 3's 50 ms) both fire at step 6
run once
{
    echo "before the loop: 0 ms"
    for k in 0 1 2 3 4 5 6 7 8 9; do
        if [ $k = 6 ]; then
            echo "timer 1 at 100 ms"
            echo "timer 2 at 100 ms"
        fi
        echo "step $k: display at $((k * 1000 / 60)) ms"
    done
} >"$work/once.expected"
diff -u "$work/once.expected" "$work/once/log" || fail "one reading per callback: not floor(k * 1000 / 60)"

[ $fails = 0 ] && echo "clock: all checks passed"
[ $fails = 0 ]
