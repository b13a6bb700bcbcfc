#!/usr/bin/python3
"""Every case of the shared validation suite turned once more (x -> R x, R
the suite's own rational rotation, about the origin: cases placed upright
become tilted, tilted ones turn twice), run with `vfsolve run --enforce
none`, and every check of expected.json compared with its exact value and
with the solver's estimate (surface checks: the area-weighted sum of the
patch estimates). Results must not depend on how a scene is turned.

    /usr/bin/python3 scripts/orientation_sweep.py [--refine K] [--tol T ...] [--vfsolve PATH]

(Debian: python3-h5py, python3-numpy, python3-yaml.)

Prints one line per case and tolerance and, for any check whose error is
above the tolerance or its estimate, a BAD line; exits 1 if there was one.
"""
import argparse, json, os, subprocess, sys, tempfile, time

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
R = np.array([[0.36, -0.8, 0.48], [0.928, 0.36, -0.096], [-0.096, 0.48, 0.872]])
POINTS, VECTORS = {"center", "origin"}, {"axis", "ref", "u", "v", "normal"}


def turned(scene, refine):
    for s in scene["surfaces"]:
        if s["type"] in ("sphere", "cylinder", "cone") and "axis" not in s:
            s["axis"] = [0, 0, 1]  # the default, made explicit so that it turns too
        for k in list(s):
            if k in POINTS or k in VECTORS:
                s[k] = [float(x) for x in R @ np.array(s[k], float)]
            elif k == "vertices":
                s[k] = [[float(x) for x in R @ np.array(p, float)] for p in s[k]]
        if refine > 1:
            s["patches"] = [refine * p for p in s.get("patches", [1, 1])]
    return scene


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--refine", type=int, default=1)
    ap.add_argument("--tol", type=float, nargs="+", default=[1e-6, 1e-8])
    ap.add_argument("--vfsolve", default=os.path.join(HERE, "..", "build", "vfsolve"))
    ap.add_argument("--suite", default=os.path.join(HERE, "..", "..", "shared", "validation"))
    a = ap.parse_args()
    checks = json.load(open(os.path.join(a.suite, "expected.json")))
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        scene_path, out = os.path.join(tmp, "s.yaml"), os.path.join(tmp, "s.h5")
        for scene_file in sorted({c["scene"] for c in checks}):
            scene = turned(yaml.safe_load(open(os.path.join(a.suite, scene_file))), a.refine)
            for tol in a.tol:
                scene.setdefault("solver", {}).update({"tolerance": tol, "enforce": "none"})
                open(scene_path, "w").write(yaml.safe_dump(scene))
                t0 = time.time()
                run = subprocess.run([a.vfsolve, "run", scene_path, "-o", out, "-q"], capture_output=True, text=True)
                if run.returncode != 0:
                    print(f"FAIL {scene_file}: {run.stderr.strip()[-300:]}")
                    bad += 1
                    continue
                with h5py.File(out, "r") as f:
                    names = [n.decode() if isinstance(n, bytes) else n for n in f["surfaces/name"][()]]
                    S, F, E = f["surface_view_factors"][()], f["view_factors"][()], f["error_estimates"][()]
                    A, first, count = f["patches/area"][()], f["surfaces/first_patch"][()], f["surfaces/patch_count"][()]
                worst = 0.0
                for c in (c for c in checks if c["scene"] == scene_file):
                    i = names.index(c["from"])
                    rows = slice(first[i], first[i] + count[i])
                    if c["kind"] == "patch_pair":
                        if a.refine > 1:
                            continue  # the patch numbering is that of the given grid
                        j = names.index(c["to"])
                        p, q = first[i] + c["from_patch"], first[j] + c["to_patch"]
                        got, est = F[p, q], E[p, q]
                    elif c["kind"] == "row_sum":
                        got, est = S[i].sum(), (A[rows, None] * E[rows, :]).sum() / A[rows].sum()
                    else:  # pair
                        j = names.index(c["to"])
                        cols = slice(first[j], first[j] + count[j])
                        got, est = S[i, j], (A[rows, None] * E[rows, cols]).sum() / A[rows].sum()
                    err = abs(got - c["value"])
                    worst = max(worst, err)
                    if err > tol or err > est + 1e-15:
                        bad += 1
                        print(f"  BAD {c['case']} tol {tol:g}: error {err:.2e}, estimate {est:.2e}")
                print(f"{scene_file:45} tol {tol:g}: worst error {worst:.1e}, {time.time() - t0:.1f} s", flush=True)
    print(f"{bad} check(s) failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
