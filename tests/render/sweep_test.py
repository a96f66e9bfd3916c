#!/usr/bin/env python3
"""sweep_test.py - every file of Debian's assimp-testmodels through softgl-render MODEL: each must
either render (exit 0, an image written) or fail cleanly (exit 1, a "softgl-render: FILE: ..."
line, no image); no crash, signal, sanitizer report or hang. The files that fail must be exactly
those in expected_failures.txt beside this script.

    sweep_test.py RENDER MODELS_DIR [JOBS]
Exit 0 pass, 1 fail, 77 skip (assimp-testmodels not installed)."""
import concurrent.futures
import os
import subprocess
import sys
import tempfile

# Texture images, binary buffers and notes are what models refer to, not models themselves.
SKIP_EXT = (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".dds", ".bin", ".txt", ".mtl")
TIMEOUT = 120  # seconds per file


def expected_failures():
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "expected_failures.txt")
    with open(path, encoding="utf-8") as f:
        return {line.split("\t", 1)[0] for line in f if line.strip() and not line.startswith("#")}


def try_one(render, models, rel, tmp):
    out = os.path.join(tmp, rel.replace("/", "_") + ".png")
    try:
        p = subprocess.run([render, os.path.join(models, rel), "-o", out, "--size", "96x72"],
                           capture_output=True, text=True, errors="replace", timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return rel, "hang", f"no result after {TIMEOUT} s"
    err = p.stderr.strip()
    if p.returncode == 0 and os.path.exists(out):
        return rel, "ok", err
    if p.returncode == 1 and not os.path.exists(out) and "softgl-render: " in err and \
            "Sanitizer" not in err:
        return rel, "fail", err.splitlines()[-1]
    return rel, "broken", f"exit code {p.returncode}: {err[-400:]}"


def main():
    if len(sys.argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    render, models = sys.argv[1], sys.argv[2]
    jobs = int(sys.argv[3]) if len(sys.argv) == 4 else (os.cpu_count() or 2)
    if not os.path.isdir(os.path.join(models, "OBJ")):
        print(f"SKIP: {models}: assimp-testmodels not installed")
        return 77
    files = sorted(os.path.relpath(os.path.join(d, f), models)
                   for d, _, names in os.walk(models) for f in names
                   if not f.lower().endswith(SKIP_EXT))
    # SGL_SWEEP_SKIP: files (comma-separated) that cannot be tried in this build, e.g. ones that
    # need the address-space limit AddressSanitizer builds go without.
    skip = set(filter(None, os.environ.get("SGL_SWEEP_SKIP", "").split(",")))
    files = [f for f in files if f not in skip]
    expected = expected_failures() - skip
    problems, rendered, failed = [], 0, 0
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for rel, result, msg in pool.map(lambda r: try_one(render, models, r, tmp), files):
            if result in ("hang", "broken"):
                problems.append(f"{rel}: {result}: {msg}")
            elif result == "fail":
                failed += 1
                if rel not in expected:
                    problems.append(f"{rel}: fails but is not in expected_failures.txt: {msg}")
            else:
                rendered += 1
                if rel in expected:
                    problems.append(f"{rel}: renders now; remove it from expected_failures.txt")
    print(f"{len(files)} files: {rendered} rendered, {failed} refused with a message")
    for p in problems:
        print(f"FAIL: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
