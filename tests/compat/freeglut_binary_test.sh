#!/bin/sh
# freeglut_binary_test.sh BUILD SRC WORK NAME FREEGLUT_BIN SHIM FRAMES KEYS - a program built
# against freeglut + Mesa (tests/glut's NAME_freeglut: DT_NEEDED libglut.so.3.12, libGL.so.1),
# run unchanged with softgl-run: libglut.so.3.12 is then softgl-glut and libGL.so.1 softgl, and
# its headless frames (SOFTGL_GLUT_OUTPUT) must match the same binary on freeglut + Mesa, driven
# as tests/glut/run_program.sh drives it (Xvfb, freeglut_shim.so). Exit 77 without Xvfb.
build=$1 src=$2 work=$3 prog=$4 bin=$5 shim=$6 frames=$7 keys=$8 name=freeglut_binary
. "$src/common.sh"
objdump -p "$bin" | grep -q 'NEEDED *libglut.so.3' || fail "$bin is not linked against freeglut"
# run_program.sh runs its candidate without arguments: a wrapper puts softgl-run in front
printf '#!/bin/sh\nexec "%s" "%s" "$@"\n' "$softgl_run" "$bin" >"$work/on_softgl"
chmod +x "$work/on_softgl"
sh "$src/../glut/run_program.sh" "$prog" "$work/on_softgl" "$bin" "$shim" "$imgcmp" "$frames" "$keys" \
    "$work/frames" "$out"
rc=$?
[ $rc -eq 0 ] || exit $rc
env -u DISPLAY SOFTGL_GLUT_OUTPUT="$work/which%03d.png" SOFTGL_GLUT_FRAMES=1 \
    "$softgl_run" --which "$bin" >/dev/null 2>"$work/which.log" || { cat "$work/which.log"; fail "softgl-run --which"; }
cat "$work/which.log"
grep -q 'libglut.so.3.12 -> .*/libsoftgl-glut.so.0' "$work/which.log" || fail "libglut.so.3.12 is not softgl-glut"
grep -q 'libGL.so.1 -> .*/libsoftgl.so.0' "$work/which.log" || fail "libGL.so.1 is not softgl"
if grep -q 'libglut.so.3.12.0\|libGLX\|libGLdispatch' "$work/which.log"; then fail "freeglut or glvnd was loaded as well"; fi
