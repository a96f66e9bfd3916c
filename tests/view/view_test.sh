#!/bin/bash
# view_test.sh VIEW RENDER PNGCMP MODELS WORKDIR [XCLOSE] - softgl-view in a real window on a private
# Xvfb server, driven by xdotool (XTEST key presses, pointer drags and wheel clicks). After each
# key the test presses g, softgl-view saves the window (status line included) and prints the
# file's name; that screenshot must equal softgl-render's image with the options the keys stand
# for, pixel for pixel outside the status line's bottom rows (both draw with the same model.c on
# softgl), while the status line itself must change with the mode. A drag must orbit as
# documented (softgl-render --view of the angles it gives, the elevation stopping at 89), the
# wheel and the arrow keys must change the image, r must bring the first one back, q must end the program
# with status 0 and nothing on stderr. Two more runs check the first frame with softgl-render's
# view options (an alpha background among them) and with a glTF file's own camera; with XCLOSE
# (tests/glut_backend's, which sends WM_DELETE_WINDOW) closing the window must end softgl-view
# with status 0 as well. Exit 77 (skipped) when Xvfb, xdotool or xauth or the test model is missing.
set -u
view=$1 render=$2 cmp=$3 models=$4 work=$5 xclose=${6:-}
for t in Xvfb xdotool xauth; do
    command -v $t >/dev/null 2>&1 ||
        { echo "SKIP: $t is not installed (Debian: xvfb xdotool xauth)"; exit 77; }
done
model=$models/OBJ/spider.obj # textured (SpiderTex.jpg, drkwood2.jpg...), three default lights
[ -f "$model" ] || { echo "SKIP: $model not found (Debian: assimp-testmodels)"; exit 77; }
size=640x400 # wide enough for the whole status line (70 glyphs of 8 pixels)
strip=18     # the status line's rows at the bottom (softgl-view's band is 17 high)

rm -rf "$work" && mkdir -p "$work/shots" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
xvfb= pid=
cleanup() {
    [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
    [ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null && wait "$xvfb" 2>/dev/null
}
trap cleanup EXIT

# A private server: a free display number (Xvfb writes it to fd 3) and a fresh MIT cookie, so
# no other client can connect to it. The server reads every cookie of its -auth file whatever
# the display number; the client's file needs the real number.
cookie=$(od -An -N16 -tx1 /dev/urandom | tr -d ' \n')
xauth -q -f "$work/server.auth" add :0 . "$cookie" 2>/dev/null
Xvfb -displayfd 3 -auth "$work/server.auth" -screen 0 1024x768x24 -nolisten tcp \
    3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
i=0
while [ ! -s "$work/display" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ -s "$work/display" ] || { echo "FAIL: Xvfb did not start: $(cat "$work/xvfb.log")"; exit 1; }
export DISPLAY=:$(cat "$work/display")
export XAUTHORITY=$work/client.auth
xauth -q -f "$XAUTHORITY" add "$DISPLAY" . "$cookie" 2>/dev/null
unset SOFTGL_GLUT_OUTPUT SOFTGL_GLUT_FRAMES SOFTGL_GLUT_KEYS

# the references: softgl-render with the options each key stands for
ref() {
    name=$1
    shift
    "$render" "$model" --size $size -o "$work/ref_$name.png" "$@" 2>"$work/ref_$name.err" ||
        fail "softgl-render $* failed: $(cat "$work/ref_$name.err")"
}
ref smooth
ref wire --shading wire
ref hidden-line --shading hidden-line
ref flat --shading flat
ref phong --shading phong
ref ortho --projection ortho
ref no-texture --no-texture
ref shadows --shadows
ref cull --cull
ref drag --view -10,40 # the drag below: 80 pixels right, 40 down at half a degree per pixel
ref clamp --view -10,89 # then 200 more down: the elevation stops at 89

# start NAME ARGS...: runs softgl-view ARGS in shots/ (where its screenshots go) and waits for
# its window, titled after the model (the last argument)
start() {
    label=$1
    shift
    title=$(basename "${@: -1}" | sed 's/[.]/[.]/g')
    (cd "$work/shots" && exec "$view" "$@" >"$work/$label.out" 2>"$work/$label.err") &
    pid=$!
    out=$work/$label.out
    wid=$(timeout 20 xdotool search --sync --onlyvisible --name "^softgl-view: $title\$" \
          2>/dev/null | head -n 1)
    if [ -z "$wid" ]; then
        fail "$label: no softgl-view window appeared: $(cat "$work/$label.err")"
        return 1
    fi
    xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
}
# quit LABEL: q must end softgl-view with status 0 and nothing on stderr
quit() {
    xdotool key q
    i=0
    while kill -0 $pid 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
    if kill -0 $pid 2>/dev/null; then
        fail "$1: softgl-view still running 10 s after q"
        return 1
    fi
    wait $pid
    rc=$?
    pid=
    [ $rc = 0 ] || fail "$1: softgl-view exited $rc after q: $(cat "$work/$1.err")"
    [ -s "$work/$1.err" ] && fail "$1: softgl-view wrote to stderr: $(cat "$work/$1.err")"
    rm -f "$work/shots"/*
}

# shot NAME [KEY]: presses KEY (default g), waits for the name softgl-view prints, and moves
# the screenshot to NAME.png
shot() {
    name=$1 key=${2:-g}
    before=$(grep -c '^softgl-view-[0-9]*\.png$' "$out")
    xdotool key "$key"
    i=0
    while [ "$(grep -c '^softgl-view-[0-9]*\.png$' "$out")" -le "$before" ]; do
        if [ $i -ge 300 ] || ! kill -0 $pid 2>/dev/null; then
            fail "$name: no screenshot within 30 s: $(cat "${out%.out}.err")"
            return 1
        fi
        sleep 0.1
        i=$((i + 1))
    done
    file=$(grep '^softgl-view-[0-9]*\.png$' "$out" | tail -n 1)
    mv "$work/shots/$file" "$work/$name.png" || fail "$name: $file was printed but not saved"
}
# same NAME REF: the screenshot equals softgl-render's image above the status line
same() {
    "$cmp" same "$work/$1.png" "$work/ref_$2.png" $strip "$work/$1_diff.png" >"$work/$1.cmp" &&
        echo "ok: $1 = softgl-render ($2)" ||
        fail "$1 is not softgl-render's $2 image: $(cat "$work/$1.cmp") (see $work/$1_diff.png)"
}
# differ A B: the images differ above the status line
differ() {
    "$cmp" differ "$work/$1.png" "$work/$2.png" $strip >"$work/$1_$2.cmp" &&
        echo "ok: $1 differs from $2" || fail "$1 should differ from $2: $(cat "$work/$1_$2.cmp")"
}
# status_differs A B: the status lines differ
status_differs() {
    "$cmp" strip "$work/$1.png" "$work/$2.png" $strip >"$work/$1_$2.strip" &&
        echo "ok: the status line of $1 differs from $2's" ||
        fail "the status line should change from $2 to $1: $(cat "$work/$1_$2.strip")"
}

start view --size $size "$model" || exit 1
shot start && same start smooth
[ "$("$cmp" info "$work/start.png" 2>&1)" = "$size" ] || fail "start.png is not $size"
xdotool key w && shot wire && same wire wire && status_differs wire start
xdotool key h && shot hidden-line && same hidden-line hidden-line
xdotool key f && shot flat && same flat flat && status_differs flat wire
xdotool key p && shot phong && same phong phong
xdotool key s o && shot ortho && same ortho ortho && status_differs ortho start
xdotool key o t && shot no-texture && same no-texture no-texture && status_differs no-texture start
differ no-texture start # the model's textures do show
xdotool key t d && shot shadows && same shadows shadows && status_differs shadows start
xdotool key d c && shot cull && same cull cull
xdotool key c && shot f12 F12 && same f12 smooth # every toggle back, and F12 saves too
xdotool key l && shot lights-off && differ lights-off start && status_differs lights-off start
xdotool key l 1 && shot light-1-off && differ light-1-off start && differ light-1-off lights-off
xdotool key 1

# the camera: a drag orbits, the wheel zooms, arrows orbit, r resets
xdotool mousemove --window "$wid" 300 200 mousedown 1 mousemove --window "$wid" 340 220 \
    mousemove --window "$wid" 380 240 mouseup 1
shot drag && differ drag start && same drag drag
xdotool mousemove --window "$wid" 300 100 mousedown 1 mousemove --window "$wid" 300 300 mouseup 1
shot clamp && same clamp clamp
xdotool mousemove --window "$wid" 300 300 mousedown 1 mousemove --window "$wid" 300 200 mouseup 1
xdotool mousemove --window "$wid" 320 200 click 4 click 4
shot wheel && differ wheel drag
xdotool key Left Up && shot arrows && differ arrows wheel
xdotool key plus && shot plus && differ plus arrows
xdotool key r && shot reset && same reset smooth

# numbering: the first unused softgl-view-NNN.png in the current directory
xdotool key g g
i=0
while [ ! -f "$work/shots/softgl-view-002.png" ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
[ "$(ls "$work/shots" | tr '\n' ' ')" = "softgl-view-001.png softgl-view-002.png " ] ||
    fail "two screenshots should be softgl-view-001.png and -002.png, not: $(ls "$work/shots")"
"$cmp" same "$work/shots/softgl-view-001.png" "$work/shots/softgl-view-002.png" $strip >/dev/null ||
    fail "two screenshots of the same view differ"

# the key summary at startup and on ?
xdotool key question
i=0
while [ "$(grep -c '^softgl-view keys:' "$out")" -lt 2 ] && [ $i -lt 50 ]; do
    sleep 0.1
    i=$((i + 1))
done
[ "$(head -n 1 "$out" | cut -c1-17)" = "softgl-view keys:" ] ||
    fail "no key summary at startup: $(head -n 1 "$out")"
[ "$(grep -c '^softgl-view keys:' "$out")" = 2 ] || fail "? did not print the keys"

quit view

# options: the first frame is softgl-render's with the same options (colour with alpha, view,
# field of view, lights, shading), and with a file's camera
opts="--shading flat --view 120,-15 --fov 60 --light 1,2,3 --light 0,0,1,0 --background 0.9,0.8,0.2,0.5"
ref options $opts
start options --size $size $opts "$model" && shot options && same options options && quit options
camera=$models/glTF2/cameras/Cameras.gltf
if [ -f "$camera" ]; then
    "$render" "$camera" --size $size -o "$work/ref_camera.png" 2>"$work/ref_camera.err" ||
        fail "softgl-render $camera: $(cat "$work/ref_camera.err")"
    start camera --size $size "$camera" && shot camera && same camera camera &&
        xdotool key Left && shot camera-orbit && differ camera-orbit camera && quit camera
fi

# the window manager's close button
if [ -x "$xclose" ] && start close --size $size "$model"; then
    "$xclose" "$wid" || fail "xclose failed"
    i=0
    while kill -0 $pid 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
    if kill -0 $pid 2>/dev/null; then
        fail "close: softgl-view still running 10 s after WM_DELETE_WINDOW"
    else
        wait $pid
        rc=$?
        pid=
        [ $rc = 0 ] && echo "ok: closing the window exits 0" ||
            fail "close: exit $rc: $(cat "$work/close.err")"
    fi
fi

[ $fails = 0 ] && echo "view x11: all checks passed"
[ $fails = 0 ]
