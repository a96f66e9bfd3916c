#!/bin/sh
# run_program.sh - one GLUT comparison test: the same program, built against softgl-glut and
# against freeglut + Mesa, is run with the same scripted frames and keys; every frame is compared
# with imgcmp (the image suite's thresholds).
#   run_program.sh NAME SOFTGL_BIN FREEGLUT_BIN SHIM IMGCMP FRAMES KEYS WORK OUT
# The freeglut run happens under Xvfb (xvfb-run) with freeglut_shim.so preloaded, which drives
# the program the way softgl-glut's headless backend does. Exit 77 (ctest skip) when Xvfb is
# missing; on failure the reference, candidate and diff images of each failing frame are in OUT.
set -u
name=$1 softgl=$2 freeglut=$3 shim=$4 imgcmp=$5 frames=$6 keys=$7 work=$8 out=$9
if ! command -v xvfb-run >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
    echo "glut.$name: Xvfb (Debian xvfb) is not installed: skipped"
    exit 77
fi
rm -rf "$work" "$out"
mkdir -p "$work/ref" "$work/cand"

# Reference: Mesa llvmpipe through GLX in Xvfb.
GALLIUM_DRIVER=llvmpipe LD_PRELOAD="$shim" SOFTGL_GLUT_OUTPUT="$work/ref/frame%03d.png" \
    SOFTGL_GLUT_FRAMES="$frames" SOFTGL_GLUT_KEYS="$keys" \
    xvfb-run -a -n 140 -s "-screen 0 640x480x24" "$freeglut" >"$work/ref.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then
    cat "$work/ref.log"
    echo "glut.$name: the freeglut reference run failed ($rc)"
    exit 1
fi

# Candidate: softgl-glut's headless backend (no display).
env -u DISPLAY SOFTGL_GLUT_OUTPUT="$work/cand/frame%03d.png" SOFTGL_GLUT_FRAMES="$frames" \
    SOFTGL_GLUT_KEYS="$keys" "$softgl" >"$work/cand.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then
    cat "$work/cand.log"
    echo "glut.$name: the softgl-glut run failed ($rc)"
    exit 1
fi

status=0
i=0
while [ $i -lt "$frames" ]; do
    f=$(printf 'frame%03d.png' $i)
    if [ ! -f "$work/ref/$f" ] || [ ! -f "$work/cand/$f" ]; then
        echo "glut.$name: $f missing (reference $(ls "$work/ref" | wc -l) frames, candidate $(ls "$work/cand" | wc -l))"
        status=1
    elif ! "$imgcmp" --name "$name/$f" --out "$out/$f" "$work/ref/$f" "$work/cand/$f"; then
        status=1
    fi
    i=$((i + 1))
done
exit $status
