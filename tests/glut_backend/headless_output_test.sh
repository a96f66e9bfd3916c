#!/bin/sh
# headless_output_test.sh DEMO ARGS PNGTOOL WORKDIR - the headless backend's frame files and its
# hostile settings: a frame replaces an existing file by a new one (a hard link to the old one
# keeps the old contents), new frames follow the umask and replaced ones keep their mode, no
# temporary is left, a link planted at a temporary-looking name is not followed, a FIFO gets the
# PNG and stays a FIFO, a directory and (as root) a full device node are refused or fail with one
# line and stay what they were; SOFTGL_GLUT_OUTPUT with a huge field width or length is refused
# at once with a short message; a SOFTGL_GLUT_KEYS coordinate out of range is named as such,
# with the whole entry; an overflowing -geometry offset is malformed, not 0.
set -u
export LC_ALL=C
demo=$1 args=$2 png=$3 work=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
mode() { stat -c %a "$1"; }

# replacing: f0.png exists (mode 600, a hard link beside it); the frame is a new file
d=$work/replace
mkdir -p "$d"
echo "old contents" >"$d/f0.png"
chmod 600 "$d/f0.png"
ln "$d/f0.png" "$d/hardlink"
(umask 027 && SOFTGL_GLUT_OUTPUT="$d/f%d.png" SOFTGL_GLUT_FRAMES=2 "$demo" >/dev/null 2>"$d/err") ||
    fail "replace run failed: $(cat "$d/err")"
[ "$(cat "$d/hardlink")" = "old contents" ] || fail "f0.png was rewritten in place, not replaced"
[ "$("$png" size "$d/f0.png")" = "160 120" ] || fail "f0.png is not the 160x120 frame"
[ "$(mode "$d/f0.png")" = 600 ] || fail "replaced f0.png has mode $(mode "$d/f0.png"), expected 600 kept"
[ "$(mode "$d/f1.png")" = 640 ] || fail "new f1.png has mode $(mode "$d/f1.png") under umask 027, expected 640"
[ "$(cd "$d" && echo * .[!.]*)" = "err f0.png f1.png hardlink .[!.]*" ] ||
    fail "files left: $(cd "$d" && echo * .[!.]*)"

# a link planted at the name a predictable temporary would have: untouched, not followed
d=$work/planted
mkdir -p "$d"
echo precious >"$d/victim"
(cd "$d" && SOFTGL_GLUT_OUTPUT=f0.png sh -c 'ln -s victim "f0.png.tmp$$" && exec "$0"' "$demo" \
    >/dev/null 2>err) || fail "planted run failed: $(cat "$d/err")"
[ "$(cat "$d/victim")" = precious ] || fail "the planted link's target was overwritten"
[ "$("$png" size "$d/f0.png")" = "160 120" ] || fail "f0.png beside a planted link is not the frame"
n=$(ls -A "$d" | grep -v -e '^f0.png$' -e '^f0.png.tmp[0-9]*$' -e '^victim$' -e '^err$' | wc -l)
[ "$n" = 0 ] || fail "files left beside the planted link: $(ls -A "$d")"

# a FIFO: the PNG goes through it, and it stays a FIFO
d=$work/fifo
mkdir -p "$d"
mkfifo "$d/fifo" || fail "mkfifo"
timeout 20 cat "$d/fifo" >"$d/got" &
reader=$!
SOFTGL_GLUT_OUTPUT="$d/fifo" "$demo" >/dev/null 2>"$d/err" || fail "FIFO run failed: $(cat "$d/err")"
wait $reader
[ -p "$d/fifo" ] || fail "the FIFO was replaced"
[ "$("$png" size "$d/got")" = "160 120" ] || fail "no frame came through the FIFO"

# a directory: exit 1, one line saying so, the directory left alone
d=$work/dir
mkdir -p "$d/out"
SOFTGL_GLUT_OUTPUT="$d/out" "$demo" >/dev/null 2>"$d/err"
rc=$?
[ $rc = 1 ] && [ "$(wc -l <"$d/err")" = 1 ] && grep -q "out: is a directory" "$d/err" ||
    fail "SOFTGL_GLUT_OUTPUT a directory: exit $rc, '$(cat "$d/err")'"
[ -d "$d/out" ] && [ -z "$(ls -A "$d/out")" ] || fail "the directory was changed"

# a character device (the full device, major 1 minor 7, made here as root): written in place, so
# the write fails with the reason; the node stays
if [ "$(id -u)" = 0 ]; then
    d=$work/dev
    mkdir -p "$d"
    mknod "$d/full" c 1 7 || fail "mknod"
    SOFTGL_GLUT_OUTPUT="$d/full" "$demo" >/dev/null 2>"$d/err"
    rc=$?
    [ $rc = 1 ] && grep -q "No space left" "$d/err" || fail "full device: exit $rc, '$(cat "$d/err")'"
    [ -c "$d/full" ] || fail "the device node was replaced"
    [ "$(ls -A "$d")" = "err
full" ] || fail "files left beside the device: $(ls -A "$d")"
fi

# hostile settings: refused at once (a 1 GB name took 15 s before) with a short message: under
# 200 bytes, or 450 for an unknown key, whose message lists the key names
bounded() { # what expected-text env...
    what=$1 text=$2 limit=200
    shift 2
    [ "$what" = "huge unknown key" ] && limit=450
    start=$(date +%s)
    timeout 20 env "$@" "$demo" >/dev/null 2>"$work/bad.err"
    rc=$?
    took=$(($(date +%s) - start))
    size=$(wc -c <"$work/bad.err")
    [ $rc = 1 ] || fail "$what: exit $rc, expected 1"
    [ $took -le 3 ] || fail "$what: took $took s"
    [ "$size" -lt $limit ] || fail "$what: a message of $size bytes"
    grep -qF -- "$text" "$work/bad.err" || fail "$what: message '$(head -c 300 "$work/bad.err")'"
}
bounded "huge field width" "SOFTGL_GLUT_OUTPUT: a field width of 4096 or more" \
    SOFTGL_GLUT_OUTPUT="$work/z%999999999d.png"
bounded "field width 4096" "SOFTGL_GLUT_OUTPUT: a field width of 4096 or more" \
    SOFTGL_GLUT_OUTPUT="$work/z%04096d.png"
long=$(printf '%05000d' 0)
bounded "5000-byte pattern" "SOFTGL_GLUT_OUTPUT is 5000 bytes long" SOFTGL_GLUT_OUTPUT="$long"
bounded "click out of range" "entry 1: 'click:2199999978:1': coordinate 2199999978 out of range" \
    SOFTGL_GLUT_OUTPUT="$work/k%d.png" SOFTGL_GLUT_KEYS="click:2199999978:1"
bounded "move out of range" "entry 2: 'shift+move:3:-100001': coordinate -100001 out of range" \
    SOFTGL_GLUT_OUTPUT="$work/k%d.png" SOFTGL_GLUT_KEYS="w,shift+move:3:-100001"
bounded "one coordinate" "entry 1: 'rclick:5' needs two coordinates" \
    SOFTGL_GLUT_OUTPUT="$work/k%d.png" SOFTGL_GLUT_KEYS="rclick:5"
bounded "huge unknown key" "unknown key 'xxxxxxxx" \
    SOFTGL_GLUT_OUTPUT="$work/k%d.png" SOFTGL_GLUT_KEYS="$(printf '%0100000d' 0 | tr 0 x)"
# the edges of the range are accepted
mkdir -p "$work/edge"
SOFTGL_GLUT_OUTPUT="$work/edge/k%d.png" SOFTGL_GLUT_FRAMES=2 \
    SOFTGL_GLUT_KEYS="click:100000:-100000,move:-100000:100000" "$demo" >/dev/null 2>"$work/edge/err" ||
    fail "coordinates at +-100000 refused: $(cat "$work/edge/err")"

# -geometry: an offset that overflows long is malformed (strtol's LONG_MIN went through as 0)
for g in 100x50+-99999999999999999999+0 100x50+1+-5 4294967297x1 100x50+100001+0 "100x50+ 5+5"; do
    SOFTGL_GLUT_OUTPUT="$work/args%d.png" "$args" -geometry "$g" >"$work/geom.log" 2>&1 ||
        fail "glut_args -geometry '$g' failed"
    grep -q "malformed -geometry" "$work/geom.log" || fail "-geometry '$g' accepted: $(grep init "$work/geom.log")"
    grep -qx "init -1 -1 300 300 mode 16" "$work/geom.log" || fail "-geometry '$g' changed the settings"
done
SOFTGL_GLUT_OUTPUT="$work/args%d.png" "$args" -geometry 100000x50+100000+0 >"$work/geom.log" 2>&1
grep -qx "init 100000 0 100000 50 mode 16" "$work/geom.log" || fail "-geometry at the limit: $(cat "$work/geom.log")"

[ $fails = 0 ] && echo "headless output: all checks passed"
[ $fails = 0 ]
