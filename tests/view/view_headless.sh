#!/bin/bash
# view_headless.sh VIEW RENDER PNGCMP MODELS WORKDIR - softgl-view on softgl-glut's headless
# backend (SOFTGL_GLUT_OUTPUT: every frame written as PNG, keys scripted by SOFTGL_GLUT_KEYS, one
# per frame), no display needed: a screenshot (g) equals the frame the window shows, status line
# included; the frames equal softgl-render's images above the status line; the run ends with
# status 0 after SOFTGL_GLUT_FRAMES frames. Exit 77 (skipped) without the test model.
set -u
view=$1 render=$2 cmp=$3 models=$4 work=$5
model=$models/OBJ/spider.obj
[ -f "$model" ] || { echo "SKIP: $model not found (Debian: assimp-testmodels)"; exit 77; }
size=640x400 strip=18
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
unset DISPLAY SOFTGL_GLUT_KEYS
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$render" "$model" --size $size -o ref_smooth.png || fail "softgl-render failed"
"$render" "$model" --size $size -o ref_hidden-line.png --shading hidden-line ||
    fail "softgl-render --shading hidden-line failed"
# frame 0: g; frame 1: h (hidden-line); frame 2: g
SOFTGL_GLUT_OUTPUT=frame%d.png SOFTGL_GLUT_FRAMES=3 SOFTGL_GLUT_KEYS=g,h,g \
    "$view" --size $size "$model" >view.out 2>view.err
rc=$?
[ $rc = 0 ] || fail "exit $rc: $(cat view.err)"
[ -s view.err ] && fail "stderr: $(cat view.err)"
[ "$(grep -c '^softgl-view-' view.out)" = 2 ] || fail "two screenshot names expected: $(cat view.out)"
check() { # check WHAT COMMAND...
    what=$1
    shift
    "$@" >cmp.txt && echo "ok: $what" || fail "$what: $(cat cmp.txt)"
}
check "screenshot 1 = frame 0, status line included" "$cmp" same softgl-view-001.png frame0.png 0
check "screenshot 2 = frame 2, status line included" "$cmp" same softgl-view-002.png frame2.png 0
check "frame 0 = softgl-render" "$cmp" same frame0.png ref_smooth.png $strip
check "frame 1 = softgl-render --shading hidden-line" "$cmp" same frame1.png ref_hidden-line.png $strip
check "the status line changes with h" "$cmp" strip frame0.png frame1.png $strip
# A window too narrow for the whole status line (320 pixels: 40 glyphs) gets its short form,
# whose band ends well before the right edge: there the bottom rows are softgl-render's image.
"$render" "$model" --size 320x240 -o ref_narrow.png || fail "softgl-render --size 320x240 failed"
SOFTGL_GLUT_OUTPUT=narrow%d.png SOFTGL_GLUT_FRAMES=1 "$view" --size 320x240 "$model" \
    >narrow.out 2>narrow.err || fail "narrow window: $(cat narrow.err)"
check "narrow window: the short status line ends before the right edge" \
    "$cmp" corner narrow0.png ref_narrow.png $strip 64
check "narrow window: the status line is drawn" "$cmp" strip narrow0.png ref_narrow.png $strip
[ $fails = 0 ] && echo "view headless: all checks passed"
[ $fails = 0 ]
