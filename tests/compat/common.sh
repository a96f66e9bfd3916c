# common.sh - sourced by the tests/compat scripts. Expects $build (the build tree), $src (this
# directory), $work (a scratch directory, emptied here) and $name (the test's name).
#   reference CMD...  runs CMD on Mesa (no softgl on any path, llvmpipe) writing $work/reference.png
#   candidate CMD...  runs CMD writing $work/candidate.png, expecting softgl
#   compare           imgcmp with the image tests' thresholds (tests/image/thresholds.h); on
#                     failure the reference, candidate and diff images go to
#                     $build/test-output/compat/$name
# Each CMD gets the PNG path as its last argument and must print GL_RENDERER=...: the reference
# must not be softgl, the candidate must be (the check that the process really got softgl).
set -u
rm -rf "$work" && mkdir -p "$work" || exit 1
out="$build/test-output/compat/$name"
rm -rf "$out"
imgcmp=$build/tests/image/bin/imgcmp
softgl_run=$build/softgl-run
fail() { echo "FAIL ($name): $*"; exit 1; }

reference() {
    env -u LD_LIBRARY_PATH -u LD_PRELOAD GALLIUM_DRIVER=llvmpipe "$@" "$work/reference.png" \
        >"$work/reference.log" 2>&1 || { cat "$work/reference.log"; fail "the Mesa run failed: $*"; }
    grep -q '^GL_RENDERER=' "$work/reference.log" || { cat "$work/reference.log"; fail "the Mesa run printed no GL_RENDERER"; }
    if grep -q '^GL_RENDERER=.*softgl' "$work/reference.log"; then
        fail "the reference run got softgl instead of Mesa: $(grep GL_RENDERER "$work/reference.log")"
    fi
}

candidate() {
    "$@" "$work/candidate.png" >"$work/candidate.log" 2>&1 ||
        { cat "$work/candidate.log"; fail "the softgl run failed: $*"; }
    grep -q '^GL_RENDERER=softgl' "$work/candidate.log" ||
        { cat "$work/candidate.log"; fail "the process did not get softgl"; }
}

compare() {
    "$imgcmp" --name "$name" --out "$out" "$work/reference.png" "$work/candidate.png" ||
        fail "images differ beyond the thresholds; see $out"
}
