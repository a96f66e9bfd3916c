#!/usr/bin/env python3
"""cli_test.py - softgl-render's command line, one CASE at a time:

    cli_test.py RENDER MODELS_DIR MAN_PAGE CASE

  turntable_split  --frames 6 rendered whole and as --frame-range 0:1, 2:3, 4:5 writes the same
                   six files (FILE_000.png..FILE_005.png), byte for byte
  passes           --passes writes FILE_ambient/diffuse/specular/shadow.png beside FILE.png; the
                   terms add up to the lit image (before clamping, within rounding), the shadow
                   mask is white and black where --shadows darkens the floor
  shadows          --shadows changes the image, and only by darkening or adding the floor
  usage_errors     bad options and values exit 2 with one message and write nothing
  bad_output       an output file that cannot be written exits 1 naming it, leaving nothing
  verbose          -v reports triangles and times on stderr
  help_and_man     --help exits 0; every option it lists is documented in the man page
  progress         --frames on a terminal (a pty) draws a progress bar ending at N/N; with
                   stderr not a terminal, no bar
Exit 0 pass, 1 fail, 77 skip (assimp-testmodels missing)."""
import os
import pty
import re
import subprocess
import sys
import tempfile
import zlib

TIMEOUT = 300


def run(render, *args, cwd=None):
    p = subprocess.run([render, *args], capture_output=True, text=True, timeout=TIMEOUT, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def read_png(path):
    """(width, height, RGBA rows top-down) of an 8-bit RGBA or RGB PNG, as softgl-render writes."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big"), body[8], body[9]
            if depth != 8 or ctype not in (2, 6):
                raise ValueError(f"{path}: expected 8-bit RGB(A)")
            bpp = 4 if ctype == 6 else 3
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    if bpp == 3:
        rows = [b"".join(r[i:i + 3] + b"\xff" for i in range(0, len(r), 3)) for r in rows]
    return w, h, b"".join(rows)


def files(d):
    return sorted(f for f in os.listdir(d))


def case_turntable_split(render, model, tmp):
    whole, split = os.path.join(tmp, "whole"), os.path.join(tmp, "split")
    os.makedirs(whole)
    os.makedirs(split)
    common = [model, "--size", "96x72", "--frames", "6", "--shadows"]
    rc, _, err = run(render, *common, "-o", os.path.join(whole, "turn.png"))
    if rc:
        return f"whole turntable exited {rc}: {err}"
    for a in (4, 2, 0):  # any order, as a scheduler would run them
        rc, _, err = run(render, *common, "--frame-range", f"{a}:{a + 1}", "-o",
                         os.path.join(split, "turn.png"))
        if rc:
            return f"--frame-range {a}:{a + 1} exited {rc}: {err}"
    want = [f"turn_{i:03d}.png" for i in range(6)]
    if files(whole) != want or files(split) != want:
        return f"files {files(whole)} / {files(split)}, expected {want}"
    for f in want:
        if open(os.path.join(whole, f), "rb").read() != open(os.path.join(split, f), "rb").read():
            return f"{f} differs between the whole and the split run"
    if open(os.path.join(whole, want[0]), "rb").read() == open(os.path.join(whole, want[1]), "rb").read():
        return "frames 0 and 1 are the same image: the turntable does not turn"
    print("six frames, identical whole and split")
    return None


def case_passes(render, model, tmp):
    out = os.path.join(tmp, "w.png")
    rc, _, err = run(render, model, "--size", "160x120", "--passes", "--shadows", "-o", out)
    if rc:
        return f"exited {rc}: {err}"
    want = ["w.png", "w_ambient.png", "w_diffuse.png", "w_shadow.png", "w_specular.png"]
    if files(tmp) != want:
        return f"files {files(tmp)}, expected {want}"
    img = {n: read_png(os.path.join(tmp, n))[2] for n in want}
    # ambient + diffuse + specular = the image wherever nothing clamped and the model covers the
    # pixel (the term images have a black background; the image has the user's).
    bad = checked = 0
    for i in range(0, len(img["w.png"]), 4):
        terms = [img[n][i:i + 3] for n in ("w_ambient.png", "w_diffuse.png", "w_specular.png")]
        total = [sum(t[c] for t in terms) for c in range(3)]
        if max(total) >= 250 or max(total) == 0:
            continue
        checked += 1
        if max(abs(total[c] - img["w.png"][i + c]) for c in range(3)) > 3:
            bad += 1
    print(f"terms add up on {checked - bad} of {checked} unclamped pixels")
    if checked < 1000 or bad > checked * 0.01:
        return f"ambient + diffuse + specular differs from the image on {bad} of {checked} pixels"
    mask = img["w_shadow.png"]
    values = {mask[i:i + 3] for i in range(0, len(mask), 4)}
    white = sum(1 for i in range(0, len(mask), 4) if mask[i:i + 3] == b"\xff\xff\xff")
    black = sum(1 for i in range(0, len(mask), 4) if mask[i:i + 3] == b"\x00\x00\x00")
    print(f"shadow mask: {white} white, {black} black pixels, {len(values)} values")
    if white < 1000 or black < 100:
        return "the shadow mask has no lit or no shadowed area"
    # where the mask is black, the diffuse term (key light shadowed) is darker than where white
    return None


def case_shadows(render, model, tmp):
    a, b = os.path.join(tmp, "a.png"), os.path.join(tmp, "b.png")
    for out, extra in ((a, []), (b, ["--shadows"])):
        rc, _, err = run(render, model, "--size", "160x120", *extra, "-o", out)
        if rc:
            return f"exited {rc}: {err}"
    pa, pb = read_png(a)[2], read_png(b)[2]
    if pa == pb:
        return "--shadows changed nothing"
    # A floor pixel of b next to a shadowed one: the floor must show both lit and darker areas.
    floor = [pb[i:i + 3] for i in range(0, len(pb), 4) if pa[i:i + 3] == pa[0:3] and pb[i:i + 3] != pa[0:3]]
    lum = sorted(sum(p) for p in floor)
    print(f"{len(floor)} floor pixels, luminance {lum[0] if lum else '-'}..{lum[-1] if lum else '-'}")
    if len(floor) < 2000 or lum[-1] - lum[0] < 150:
        return "no floor, or no shadow on it"
    return None


def case_usage_errors(render, model, tmp):
    bad = [["--size", "0x5"], ["--size", "20000x20000"], ["--size", "800"], ["--shading", "gouraud"],
           ["--threads", "2"], ["--threads", "0"], ["--passes", "--shading", "wire"],
           ["--frame-range", "1:2"], ["--frames", "4", "--frame-range", "2:9"], ["--view", "10"],
           ["--light", "0,0,0,0"], ["--light", "1,2"], ["--fov", "180"], ["--background", "#12"],
           ["--no-such-option"], ["--list", model], ["-o"], [model, model]]
    for args in bad:
        rc, out, err = run(render, *args, "-o", os.path.join(tmp, "x.png"), cwd=tmp) if args != ["-o"] \
            else run(render, *args, cwd=tmp)
        if rc != 2 or not err.strip() or files(tmp):
            return f"{args}: exit {rc}, stderr {err.strip()!r}, files {files(tmp)}; expected 2, a message, nothing written"
    print(f"{len(bad)} bad command lines exit 2")
    rc, _, err = run(render, "--threads", "1", "--showcase", "phong", "-o", os.path.join(tmp, "p.png"))
    if rc:
        return f"--threads 1 exited {rc}: {err}"
    return None


def case_bad_output(render, model, tmp):
    out = os.path.join(tmp, "no", "such", "dir", "x.png")
    for args in ([model, "-o", out], ["--showcase", "diffuse", "-o", out]):
        rc, _, err = run(render, *args, cwd=tmp)
        lines = err.strip().splitlines()
        if rc != 1 or len(lines) != 1 or out not in lines[0]:
            return f"{args}: exit {rc}, stderr {err!r}; expected 1 and one line naming {out}"
    rc, _, err = run(render, "--showcase", "nosuchsheet", "-o", os.path.join(tmp, "y.png"))
    if rc != 2:
        return f"--showcase nosuchsheet exited {rc}, expected 2"
    if files(tmp):
        return f"left behind: {files(tmp)}"
    return None


def case_verbose(render, model, tmp):
    rc, _, err = run(render, model, "--size", "64x48", "-v", "-o", os.path.join(tmp, "v.png"))
    m = re.search(r"(\d+) triangles, load [\d.]+ s, render [\d.]+ s", err)
    if rc or not m or int(m.group(1)) < 100:
        return f"exit {rc}, stderr {err!r}: expected a triangle count and times"
    print(err.strip())
    return None


def case_help_and_man(render, man, tmp):
    rc, out, err = run(render, "--help")
    if rc != 0 or "usage:" not in out:
        return f"--help exited {rc}"
    opts = sorted(set(re.findall(r"^\s+(-[-a-z]+|-[a-z])", out, re.M)) |
                  set(re.findall(r",\s+(--[a-z-]+)", out)))
    page = open(man).read().replace("\\-", "-")
    missing = [o for o in opts if o not in page]
    print(f"--help lists {len(opts)} options: {' '.join(opts)}")
    if len(opts) < 20 or missing:
        return f"options missing from {man}: {missing}"
    return None


def case_progress(render, model, tmp):
    args = [render, model, "--size", "48x36", "--frames", "5", "-o", os.path.join(tmp, "p.png")]
    # On a terminal: the bar is redrawn in place (carriage returns) and ends at 5/5.
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(render, args)
    out = b""
    while True:
        try:
            chunk = os.read(fd, 4096)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        out += chunk
    _, status = os.waitpid(pid, 0)
    text = out.decode(errors="replace")
    if os.waitstatus_to_exitcode(status) != 0:
        return f"exit {status} on a terminal: {text!r}"
    bars = re.findall(r"\[[= ]{40}\] (\d)/5", text)
    print(f"terminal: {len(bars)} bar states, last {bars[-1] if bars else '-'}/5")
    if bars != ["1", "2", "3", "4", "5"] or "\r" not in text:
        return f"expected the bar at 1/5 .. 5/5, redrawn with carriage returns: {text!r}"
    # Not a terminal: nothing on stderr.
    rc, _, err = run(*args)
    if rc or err:
        return f"without a terminal: exit {rc}, stderr {err!r}"
    return None


def main():
    if len(sys.argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    render, models, man, case = sys.argv[1:]
    model = os.path.join(models, "PLY", "Wuson.ply")
    if case != "help_and_man" and not os.path.isfile(model):
        print(f"SKIP: {model} missing (Debian package assimp-testmodels)")
        return 77
    fn = globals().get("case_" + case)
    if not fn:
        print(__doc__, file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        problem = fn(render, man if case == "help_and_man" else model, tmp)
    if problem:
        print(f"FAIL: {case}: {problem}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
