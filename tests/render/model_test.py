#!/usr/bin/env python3
"""model_test.py - one softgl-render MODEL case: a model that must render (exit 0, an image
that is not just background; with --textured also different from its --no-texture render) or
bad input that must fail (exit 1, one stderr line naming the file, no output or core file left,
within CRASH_BOUND seconds).

    model_test.py RENDER MODELS_DIR CASE
CASE names an entry of CASES below. Exit 0 pass, 1 fail, 77 skip (Debian's assimp-testmodels
not installed)."""
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

# name: (file under MODELS_DIR, expectation). "ok" renders, "textured" renders and its texture
# shows, "framed" renders through the file's camera with the model filling a fair part of the
# image (the Collada duck's camera, yfov 37.8 degrees, shows it over about 7% of the pixels; a
# field of view read as a half angle shrinks it below 1%), "fail" is bad input. "@badjpeg" is the spider OBJ with its JPEG texture cut short
# (bad input), "@nojpeg" the same without that file (a warning, drawn untextured).
# A third field is a pattern the one stderr line must match. The "@ply..." files are damaged
# PLY files built from assimp-testmodels' cubes on which assimp 5.2 itself fails: it loops
# forever on a header that ends before end_header, segfaults on binary data right after
# "end_header" without its newline, and aborts on an assertion in its triangulation of an
# ASCII file cut in its vertex list. softgl-render imports in a child process, so each must be
# an ordinary failure (exit 1, the one line, no core file) within CRASH_BOUND seconds. On the
# binary file assimp reads past its buffer, and what it finds there depends on the address
# layout: it segfaults in most runs and loops in the others, so either message passes.
CASES = {
    "spider_obj": ("OBJ/spider.obj", "textured"),
    "wuson_ply": ("PLY/Wuson.ply", "ok"),
    "box_gltf": ("glTF2/BoxTextured-glTF/BoxTextured.gltf", "textured"),
    "box_glb_embedded": ("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", "textured"),
    "spider_stl": ("STL/Spider_binary.stl", "ok"),
    "cameras_gltf": ("glTF2/cameras/Cameras.gltf", "ok"),
    "camera_collada": ("Collada/duck.dae", "framed"),
    "missing_file": ("no/such/model.obj", "fail"),
    "empty_obj": ("invalid/empty.obj", "fail"),
    "malformed_obj": ("invalid/malformed.obj", "fail"),
    "out_of_memory_off": ("invalid/OutOfMemory.off", "fail"),
    "not_a_model": ("invalid/readme.txt", "fail"),
    "bad_texture": ("@badjpeg", "fail"),
    "missing_texture": ("@nojpeg", "ok"),
    "ply_header_hang": ("@plyhang", "fail", r"cannot import: assimp timed out after 2 s$"),
    "ply_binary_crash": ("@plycrash", "fail",
                         r"cannot import: assimp (crashed \(signal 11\)|timed out after 2 s)$"),
    "ply_triangulate_abort": ("@plyabort", "fail",
                              r"cannot import: assimp crashed \(signal 6\) after: ai_assert "
                              r"failure in .*TriangulateProcess"),
    "huge_coordinates": ("@huge17", "ok"),
    "too_large_to_frame": ("@huge20", "fail", r"vertex coordinates too large to frame"),
}

# "@hugeNN" is a tetrahedron whose coordinates are 10^NN: at 10^17 it must render; at 10^20 GL's
# float arithmetic overflows (squared eye-space distances; neither softgl nor Mesa draws it, and
# the bounding radius itself overflowed to infinity), so it must be refused with a message
# instead of an empty image with exit status 0.

# The import timeout the "@ply..." cases run with (SOFTGL_IMPORT_TIMEOUT; the default, 60 s,
# would make the hang case slow), and the time each "fail" case must finish in.
IMPORT_TIMEOUT = "2"
CRASH_BOUND = 20


def damaged_ply(models, kind, path):
    """Writes one of the damaged PLY files described above CASES to path."""
    ply = os.path.join(models, "PLY")
    if kind == "@plyhang":
        data = b"ply\nformat ascii 1.0\n"
    elif kind == "@plycrash":
        with open(os.path.join(ply, "cube_binary.ply"), "rb") as f:
            data = f.read().replace(b"end_header\n", b"end_header7", 1)
    else:
        with open(os.path.join(ply, "cube_uv.ply"), "rb") as f:
            data = f.read(790)
    with open(path, "wb") as f:
        f.write(data)

SIZE = "160x120"
TIMEOUT = 120  # seconds; a hang is a failure, not a stuck test suite


def read_ppm(path):
    """(width, height, bytes) of a binary PPM as softgl-render writes it (maxval 255)."""
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # P6, width, height, maxval, separated by whitespace
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    if fields[0] != b"P6" or fields[3] != b"255":
        raise ValueError(f"{path}: not an 8-bit binary PPM")
    w, h = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:pos + 1 + 3 * w * h]
    if len(pixels) != 3 * w * h:
        raise ValueError(f"{path}: short pixel data")
    return w, h, pixels


def allow_core():
    """In the child before exec: core files allowed (up to the hard limit), so that a crash of
    softgl-render itself would leave one in the working directory for the check to find."""
    soft, hard = resource.getrlimit(resource.RLIMIT_CORE)
    resource.setrlimit(resource.RLIMIT_CORE, (hard, hard))


def run(render, model, out, extra=(), timeout=TIMEOUT, cwd=None):
    cmd = [render, model, "-o", out, "--size", SIZE, *extra]
    env = dict(os.environ, SOFTGL_IMPORT_TIMEOUT=IMPORT_TIMEOUT)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace",
                           timeout=timeout, cwd=cwd, env=env, preexec_fn=allow_core)
    except subprocess.TimeoutExpired:
        return None, f"no result after {timeout} s"
    return p.returncode, p.stderr


def covered(pixels):
    """Fraction of pixels that differ from the top-left (background) pixel."""
    bg = pixels[0:3]
    n = len(pixels) // 3
    return sum(1 for i in range(n) if pixels[3 * i:3 * i + 3] != bg) / n


def main():
    if len(sys.argv) != 4 or sys.argv[3] not in CASES:
        print(__doc__, file=sys.stderr)
        return 2
    render, models, case = sys.argv[1:]
    rel, expect, pattern = (CASES[case] + (None,))[:3]
    if not os.path.isdir(os.path.join(models, "OBJ")):
        print(f"SKIP: {models}: assimp-testmodels not installed")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        if rel in ("@badjpeg", "@nojpeg"):
            for f in ("spider.obj", "spider.mtl", "wal67ar_small.jpg", "wal69ar_small.jpg",
                      "drkwood2.jpg", "engineflare1.jpg"):
                shutil.copy(os.path.join(models, "OBJ", f), tmp)
            if rel == "@badjpeg":
                with open(os.path.join(models, "OBJ", "SpiderTex.jpg"), "rb") as f:
                    head = f.read(1000)
                with open(os.path.join(tmp, "SpiderTex.jpg"), "wb") as f:
                    f.write(head)
            model = os.path.join(tmp, "spider.obj")
        elif rel.startswith("@huge"):
            model = os.path.join(tmp, "huge.obj")
            e = rel[len("@huge"):]
            with open(model, "w") as f:
                f.write(f"v -1e{e} -1e{e} -1e{e}\nv 1e{e} -1e{e} 1e{e}\nv 0 1e{e} 0\n"
                        f"v 1e{e} 1e{e} -1e{e}\nf 1 2 3\nf 1 3 4\nf 2 4 3\nf 1 4 2\n")
        elif rel.startswith("@ply"):
            model = os.path.join(tmp, rel[1:] + ".ply")
            damaged_ply(models, rel, model)
        else:
            model = os.path.join(models, rel)
        out = os.path.join(tmp, "out.ppm")
        if expect == "fail":
            t = time.monotonic()
            rc, err = run(render, model, out, timeout=CRASH_BOUND, cwd=tmp)
            t = time.monotonic() - t
            lines = err.strip().splitlines()
            problems = []
            if rc != 1:
                problems.append(f"exit code {rc}, expected 1")
            if len(lines) != 1 or model not in lines[0]:
                problems.append("expected one stderr line naming the model")
            elif pattern and not re.search(pattern, lines[0]):
                problems.append(f"the message does not match {pattern!r}")
            cores = [f for f in os.listdir(tmp) if f.startswith("core")]
            if cores:
                problems.append(f"core files: {cores}")
            print(f"{case}: {t:.2f} s")
            if os.path.exists(out):
                problems.append("an output file was left behind")
            leftovers = [f for f in os.listdir(tmp) if f.startswith(("out", "core"))]
            if leftovers:
                problems.append(f"files left behind: {leftovers}")
            print(f"{case}: {model}: stderr: {err.strip()}")
            for p in problems:
                print(f"FAIL: {case}: {p}")
            return 1 if problems else 0
        rc, err = run(render, model, out)
        if rc != 0 or not os.path.exists(out):
            print(f"FAIL: {case}: exit code {rc}, no image: {err.strip()}")
            return 1
        if err.strip():
            print(f"{case}: stderr: {err.strip()}")
        w, h, pixels = read_ppm(out)
        cover = covered(pixels)
        print(f"{case}: {w}x{h}, {100 * cover:.1f}% of the pixels are the model")
        if (w, h) != tuple(int(v) for v in SIZE.split("x")):
            print(f"FAIL: {case}: size {w}x{h}, asked for {SIZE}")
            return 1
        if cover < 0.005:
            print(f"FAIL: {case}: the image is blank")
            return 1
        if expect == "framed" and not 0.04 <= cover <= 0.15:
            print(f"FAIL: {case}: the file's camera shows the model over {100 * cover:.1f}% of the "
                  "image, expected 4..15%")
            return 1
        if expect == "textured":
            plain = os.path.join(tmp, "plain.ppm")
            rc, err = run(render, model, plain, ["--no-texture"])
            if rc != 0:
                print(f"FAIL: {case}: --no-texture: exit code {rc}: {err.strip()}")
                return 1
            if read_ppm(plain)[2] == pixels:
                print(f"FAIL: {case}: the texture does not show (same image with --no-texture)")
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
