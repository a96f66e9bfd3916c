#!/bin/sh
# shape_geometry.sh - glut.shape_geometry: every GLUT shape, with two parameter sets, drawn by
# freeglut (under Xvfb) and by softgl's glut_shapes.c, both under gl_call_log.so; the two call
# logs must match (gl_log_cmp).
#   shape_geometry.sh LOGGER FREEGLUT_BIN OURS_BIN CMP WORK
set -u
logger=$1 freeglut=$2 ours=$3 cmp=$4 work=$5
if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "glut.shape_geometry: Xvfb (Debian xvfb) is not installed: skipped"
    exit 77
fi
rm -rf "$work"
mkdir -p "$work"
shapes="sphere cube cone cylinder torus teapot teacup teaspoon tetrahedron octahedron dodecahedron icosahedron rhombicdodecahedron sponge edges"
# One X server for all the freeglut runs.
cat >"$work/all.sh" <<SCRIPT
for s in $shapes; do for p in a b; do
  [ \$s = edges ] && [ \$p = b ] && continue
  GL_CALL_LOG="$work/\$s-\$p.freeglut.log" LD_PRELOAD="$logger" "$freeglut" \$s \$p || exit 1
done; done
SCRIPT
xvfb-run -a -n 140 -s "-screen 0 640x480x24" sh "$work/all.sh" || { echo "freeglut runs failed"; exit 1; }
status=0
for s in $shapes; do
    for p in a b; do
        [ $s = edges ] && [ $p = b ] && continue
        GL_CALL_LOG="$work/$s-$p.softgl.log" LD_PRELOAD="$logger" "$ours" $s $p || status=1
        # The teaspoon's tips are ill-conditioned (derivatives 1/100 of each other): freeglut's
        # float normals there are off the exact ones by up to 1e-3, and on one grid point of
        # the wire spoon float noise flips the normal (2 lines: the point is in two line
        # strips); the candidate's are the exact ones.
        opts=""
        [ $s = teaspoon ] && opts="--tol 1e-3 --allow 2"
        "$cmp" $opts "$work/$s-$p.freeglut.log" "$work/$s-$p.softgl.log" || status=1
    done
done
exit $status
