#!/bin/sh
# glfw_test.sh BUILD SRC WORK CLIENT - the GLFW client (GLFW_OSMESA_CONTEXT_API) on a private
# Xvfb server, Debian's GLFW being X11-only: on Mesa, then through softgl-run. Exit 77 when Xvfb
# is not installed.
build=$1 src=$2 work=$3 client=$4 name=glfw
. "$src/common.sh"
command -v Xvfb >/dev/null 2>&1 || { echo "SKIP: Xvfb is not installed (Debian: xvfb)"; exit 77; }
# a free display number, chosen by Xvfb and written to fd 3
Xvfb -displayfd 3 -screen 0 320x240x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
i=0
while [ ! -s "$work/display" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ -s "$work/display" ] || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
DISPLAY=:$(cat "$work/display")
export DISPLAY
reference "$client"
candidate "$softgl_run" "$client"
compare
