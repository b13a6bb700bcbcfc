#!/usr/bin/python3
"""Reproduce the seed paper's two view-factor tests with vfsolve and print a
Markdown table (see docs/seed.md).

Usage: /usr/bin/python3 scripts/seed_table.py [VFSOLVE] [--timeout SECONDS]

VFSOLVE defaults to build/vfsolve relative to the repository root (the parent
of this script's directory). Needs h5py and numpy (Debian's python3-h5py and
python3-numpy for /usr/bin/python3).

For each seed scene (examples/seed_sphere_square.yaml and
examples/seed_sphere_in_cube.yaml) it writes, in a temporary directory,
variants with the sphere's `patches` set to [1, 1] (whole), [4, 4] (16
patches) and [4, 8] (32 patches); the square / cube faces keep one patch. Each
variant is solved with

    vfsolve run SCENE -o OUT.h5 --quiet --enforce none --threads 1 METHOD

for METHOD in --order 1, 2, 3, 4, 5, 8, 16 and --tol 1e-4, 1e-6, 1e-8.

Reported per run: F computed (sphere -> square; for the cube, the face with
the largest |F(sphere -> face) - 1/6|), absolute and relative error against
the exact value, the solver's max_error_estimate (--tol runs only; the
maximum over all patch pairs of the scene), the estimate of the reported
entry itself (sum_i A_i e_ij / A_sphere from /error_estimates), the cube
row-sum error |sum_j F(sphere -> j) - 1|, the number of hard pairs (attribute
pairs_hard: tolerance not certified), the solver time (/view_factors
attribute `seconds`), the wall time of the whole vfsolve process
(time.perf_counter around subprocess.run) and the kernel evaluations.
Flagged below the table: a --tol run whose error exceeds the tolerance or an
estimate, whose max_error_estimate exceeds the tolerance, or with hard pairs.
A run that fails or exceeds the timeout is reported as a row, not dropped;
runs longer than 60 s wall are flagged with "(>60 s)".
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

EXACT_SQUARE = math.asin(1.0 / 5.0) / math.pi  # 0.06409421684897493
EXACT_FACE = 1.0 / 6.0
FACES = ["x0", "x1", "y0", "y1", "z0", "z1"]

CASES = [
    # (label, example file, exact value)
    ("sphere→square", "examples/seed_sphere_square.yaml", EXACT_SQUARE),
    ("sphere in cube", "examples/seed_sphere_in_cube.yaml", EXACT_FACE),
]
PATCHES = [(1, 1), (4, 4), (4, 8)]
ORDERS = [1, 2, 3, 4, 5, 8, 16]
TOLS = ["1e-4", "1e-6", "1e-8"]
SLOW_SECONDS = 60.0


def as_text(value):
    if isinstance(value, bytes):
        return value.decode("utf-8")
    return str(value)


def scene_variant(text, patches):
    """Returns the scene text with the sphere surface's `patches:` line set
    to `patches`. The sphere block is the list item containing
    `type: sphere`; it must already have a `patches:` line."""
    items = re.split(r"(?m)^(?=  - )", text)
    done = 0
    for i, item in enumerate(items):
        if re.search(r"(?m)^\s+type:\s*sphere\s*$", item):
            new, n = re.subn(r"(?m)^(\s+patches:\s*)\[[^\]]*\]",
                             r"\g<1>[%d, %d]" % patches, item)
            if n != 1:
                raise SystemExit("sphere block without a single patches line")
            items[i] = new
            done += 1
    if done != 1:
        raise SystemExit("expected exactly one sphere surface, found %d" % done)
    return "".join(items)


def read_result(path):
    with h5py.File(path, "r") as f:
        names = [as_text(n) for n in f["surfaces/name"][()]]
        counts = [int(c) for c in f["surfaces/patch_count"][()]]
        svf = np.asarray(f["surface_view_factors"][()], dtype=float)
        attrs = f["view_factors"].attrs
        seconds = float(attrs["seconds"])
        kernel = int(attrs["kernel_evaluations"])
        hard = int(attrs["pairs_hard"]) if "pairs_hard" in attrs else None
        est = float(attrs["max_error_estimate"]) if "max_error_estimate" in attrs else None
        # Per-patch-pair estimates (absent with --order), summed to surface
        # rows: est(S -> T) = sum_{i in S, j in T} A_i e_ij / A_S.
        surf_est = None
        if "error_estimates" in f:
            e = np.asarray(f["error_estimates"][()], dtype=float)
            area = np.asarray(f["patches/area"][()], dtype=float)
            first = [int(x) for x in f["surfaces/first_patch"][()]]
            s = len(names)
            surf_est = np.zeros((s, s))
            for a in range(s):
                ia = slice(first[a], first[a] + counts[a])
                wa = area[ia] / area[ia].sum()
                for b in range(s):
                    ib = slice(first[b], first[b] + counts[b])
                    surf_est[a, b] = wa @ e[ia, ib].sum(axis=1)
    return names, counts, svf, seconds, kernel, hard, est, surf_est


def run_one(vfsolve, scene, out, method_args, timeout):
    cmd = [vfsolve, "run", scene, "-o", out, "--quiet", "--enforce", "none",
           "--threads", "1"] + method_args
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - t0, "timeout after %g s" % timeout
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        msg = (proc.stderr or proc.stdout).strip().splitlines()
        return None, wall, "exit %d: %s" % (proc.returncode, msg[-1] if msg else "")
    return out, wall, None


def fmt_e(x, digits=2):
    return "%.*e" % (digits, x)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("vfsolve", nargs="?", default=os.path.join(REPO, "build", "vfsolve"),
                    help="path to the vfsolve binary (default: build/vfsolve in the repo)")
    ap.add_argument("--timeout", type=float, default=600.0,
                    help="per-run timeout in seconds (default 600)")
    args = ap.parse_args()
    vfsolve = os.path.abspath(args.vfsolve)
    if not os.access(vfsolve, os.X_OK):
        raise SystemExit("vfsolve not found or not executable: %s" % vfsolve)

    header = ["case", "sphere patches", "method", "F computed", "abs error",
              "rel error %", "estimated error (max)", "estimate of this F",
              "row-sum error", "hard pairs", "solver s", "wall s",
              "kernel evaluations"]
    rows = []
    problems = []
    with tempfile.TemporaryDirectory(prefix="seed_table_") as tmp:
        for label, example, exact in CASES:
            with open(os.path.join(REPO, example)) as fh:
                base = fh.read()
            for patches in PATCHES:
                npatch = patches[0] * patches[1]
                tag = "%s_%dx%d" % (os.path.splitext(os.path.basename(example))[0], *patches)
                scene = os.path.join(tmp, tag + ".yaml")
                with open(scene, "w") as fh:
                    fh.write(scene_variant(base, patches))
                methods = [("order %d" % n, ["--order", str(n)], None) for n in ORDERS]
                methods += [("tol %s" % t, ["--tol", t], float(t)) for t in TOLS]
                for mlabel, margs, tol in methods:
                    out = os.path.join(tmp, "%s_%s.h5" % (tag, mlabel.replace(" ", "")))
                    res, wall, err = run_one(vfsolve, scene, out, margs, args.timeout)
                    slow = " (>60 s)" if wall > SLOW_SECONDS else ""
                    if slow:
                        problems.append("%s, %d patches, %s: wall %.1f s" % (label, npatch, mlabel, wall))
                    if err is not None:
                        problems.append("%s, %d patches, %s: FAILED (%s)" % (label, npatch, mlabel, err))
                        rows.append([label, str(npatch), mlabel, "FAILED: " + err.replace("|", "/"),
                                     "", "", "", "", "", "", "", "%.3f%s" % (wall, slow), ""])
                        continue
                    names, counts, svf, seconds, kernel, hard, est, surf_est = read_result(res)
                    si = names.index("sphere")
                    if counts[si] != npatch:
                        raise SystemExit("%s: sphere has %d patches, expected %d" % (scene, counts[si], npatch))
                    if any(c != 1 for i, c in enumerate(counts) if i != si):
                        raise SystemExit("%s: a non-sphere surface has more than one patch" % scene)
                    if label == "sphere→square":
                        tj = names.index("square")
                        f_val = svf[si, tj]
                        rowsum = ""
                    else:
                        vals = {n: svf[si, names.index(n)] for n in FACES}
                        worst = max(FACES, key=lambda n: abs(vals[n] - exact))
                        tj = names.index(worst)
                        f_val = vals[worst]
                        rowsum = fmt_e(abs(svf[si, :].sum() - 1.0))
                    abs_err = abs(f_val - exact)
                    rel = 100.0 * abs_err / exact
                    if tol is None:
                        est_txt = "–"
                    elif est is None or est < 0:
                        est_txt = "n/a"
                    else:
                        est_txt = fmt_e(est)
                    entry_est = None if surf_est is None else surf_est[si, tj]
                    entry_txt = "–" if entry_est is None else fmt_e(entry_est)
                    f_txt = "%.10f" % f_val
                    if label != "sphere→square":
                        f_txt += " (%s)" % worst
                    flag = ""
                    if tol is not None and abs_err > tol:
                        flag = " ⚠>tol"
                        problems.append("%s, %d patches, %s: abs error %.3e exceeds the tolerance"
                                        % (label, npatch, mlabel, abs_err))
                    if tol is not None and est is not None and est >= 0 and abs_err > est:
                        flag += " ⚠>est"
                        problems.append("%s, %d patches, %s: abs error %.3e exceeds max_error_estimate %.3e"
                                        % (label, npatch, mlabel, abs_err, est))
                    elif tol is not None and entry_est is not None and abs_err > entry_est:
                        flag += " ⚠>entry est"
                        problems.append("%s, %d patches, %s: abs error %.3e exceeds the estimate %.3e of this F"
                                        % (label, npatch, mlabel, abs_err, entry_est))
                    if tol is not None and est is not None and est > tol:
                        problems.append("%s, %d patches, %s: max_error_estimate %.3e above the tolerance"
                                        % (label, npatch, mlabel, est))
                    if hard:
                        problems.append("%s, %d patches, %s: %d hard pair(s), tolerance not certified"
                                        % (label, npatch, mlabel, hard))
                    rows.append([label, str(npatch), mlabel, f_txt, fmt_e(abs_err) + flag,
                                 "%.3g" % rel, est_txt, entry_txt, rowsum,
                                 "" if hard is None else str(hard), "%.4g" % seconds,
                                 "%.3f%s" % (wall, slow), str(kernel)])
                    sys.stderr.write("done: %s %d %s\n" % (label, npatch, mlabel))

    print("Exact: F(sphere→square) = asin(1/5)/π = %.17g; F(sphere→cube face) = 1/6; "
          "cube row sum = 1." % EXACT_SQUARE)
    print()
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print()
    print("Cube rows: F computed is the face with the largest |F − 1/6| (face named); "
          "row-sum error is |Σ_j F(sphere→j) − 1|. Estimated error (max) is the "
          "/view_factors attribute max_error_estimate (max over all patch pairs of the "
          "scene); estimate of this F is Σ_i A_i e_ij / A_sphere from /error_estimates "
          "for the reported entry. Hard pairs: attribute pairs_hard (tolerance not "
          "certified). ⚠>tol: error above the requested --tol; ⚠>est: error above "
          "max_error_estimate; ⚠>entry est: error above the estimate of this F.")
    if problems:
        print()
        print("Flagged:")
        for p in problems:
            print("- " + p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
