#!/bin/bash
# view_errors.sh VIEW MODELS WORKDIR - softgl-view's failures, no display needed: a missing
# model file exits 1 with one line naming the file; bad options, softgl-render's file options
# and a missing MODEL exit 2 with a message naming the option; --help exits 0; with no display
# at all (DISPLAY unset) a good model exits 1 with one line that says so; damaged PLY files that
# assimp hangs, crashes or aborts on exit 1 with one line too (the import runs in a child
# process), within 20 s and without a core file. Nothing may be written.
set -u
view=$1 models=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
cd "$work" || exit 1
unset SOFTGL_GLUT_OUTPUT SOFTGL_GLUT_FRAMES SOFTGL_GLUT_KEYS
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect STATUS PATTERN ARGS...: exit STATUS, exactly one line on stderr matching PATTERN
# (grep -E), at most the "try --help" hint after it, and no stdout
expect() {
    want=$1 pattern=$2
    shift 2
    timeout 20 env -u DISPLAY "$view" "$@" >out.txt 2>err.txt
    rc=$?
    msg=$(head -n 1 err.txt)
    extra=$(tail -n +2 err.txt | grep -v "^try 'softgl-view --help'$")
    if [ $rc != "$want" ]; then
        fail "softgl-view $*: exit $rc, expected $want ($(cat err.txt))"
    elif ! printf '%s\n' "$msg" | grep -Eq -- "$pattern"; then
        fail "softgl-view $*: message '$msg' does not match '$pattern'"
    elif [ -n "$extra" ] || [ -s out.txt ]; then
        fail "softgl-view $*: more output than one line: $(cat err.txt out.txt)"
    else
        echo "ok: softgl-view $* -> $rc: $msg"
    fi
}

expect 1 '^softgl-view: /nonexistent/dir/model\.obj: ' /nonexistent/dir/model.obj
expect 2 '--bogus' --bogus model.obj
expect 2 '--shading.*shiny' --shading shiny model.obj
expect 2 '--size.*0x0' --size 0x0 model.obj
expect 2 'no MODEL' --size 320x240
expect 2 '-o is a softgl-render option' -o out.png model.obj
expect 2 '--frames is a softgl-render option' --frames=4 model.obj
expect 2 'more than one MODEL' a.obj b.obj
expect 2 '-geometry needs a value' model.obj -geometry

env -u DISPLAY "$view" --help >help.txt 2>&1
rc=$?
[ $rc = 0 ] && grep -q '^usage: softgl-view \[OPTIONS\] MODEL' help.txt &&
    grep -q -- '--shading MODE' help.txt && echo "ok: --help" ||
    fail "--help: exit $rc, $(head -n 2 help.txt)"

model=$models/OBJ/spider.obj
if [ -f "$model" ]; then
    # softgl-glut's own message, one line naming the problem, exit 1
    expect 1 'DISPLAY is not set' "$model"
else
    echo "note: $model not found (Debian: assimp-testmodels), no-display case not run"
fi
# The damaged files of tests/render/model_test.py: a PLY header without end_header (assimp
# loops), binary data right after "end_header" without its newline (assimp segfaults, or loops
# in some address layouts), an ASCII PLY cut in its vertex list (a failed assertion aborts).
if [ -f "$models/PLY/cube_binary.ply" ] && [ -f "$models/PLY/cube_uv.ply" ]; then
    ulimit -c unlimited 2>/dev/null # a crash of softgl-view itself would leave a core here
    export SOFTGL_IMPORT_TIMEOUT=2
    printf 'ply\nformat ascii 1.0\n' >hang.ply
    perl -0pe 's/end_header\n/end_header7/' <"$models/PLY/cube_binary.ply" >crash.ply
    head -c 790 "$models/PLY/cube_uv.ply" >abort.ply
    expect 1 '^softgl-view: hang\.ply: cannot import: assimp timed out after 2 s$' hang.ply
    expect 1 '^softgl-view: crash\.ply: cannot import: assimp (crashed \(signal 11\)|timed out after 2 s)$' crash.ply
    expect 1 '^softgl-view: abort\.ply: cannot import: assimp crashed \(signal 6\) after: ai_assert' abort.ply
    rm -f hang.ply crash.ply abort.ply
    unset SOFTGL_IMPORT_TIMEOUT
else
    echo "note: $models/PLY not found (Debian: assimp-testmodels), damaged-PLY cases not run"
fi
rm -f out.txt err.txt help.txt
[ -z "$(ls -A)" ] || fail "files left behind: $(ls -A)"
[ $fails = 0 ] && echo "view errors: all checks passed"
[ $fails = 0 ]
