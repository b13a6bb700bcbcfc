#!/usr/bin/python3
"""Bodies on or just above a plate, upright and turned: the same scene run
twice, once as placed and once rotated by R (the shared suite's rational
rotation) and moved, with `vfsolve run --enforce none`. The physics does not
depend on how a scene is turned, so the two results must agree within the
sum of their estimates, entry by entry and for F(body -> plate).

    /usr/bin/python3 scripts/body_on_plate_sweep.py [KIND ...] [--vfsolve PATH]

KIND: sphere, cone (a frustum lying on the plate), disk (standing on its
rim), tube (an open cylinder standing on its end); all four by default.
Each at a gap of 1e-3 and touching, one patch each and grids [2, 3] / [3, 4],
at --tol 1e-6 and 1e-8. Prints one line per run pair and exits 1 if any is
INCONSISTENT. (Debian: python3-h5py, python3-numpy.)
"""
import argparse, os, subprocess, sys, tempfile, time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
R = np.array([[0.36, -0.8, 0.48], [0.928, 0.36, -0.096], [-0.096, 0.48, 0.872]])


def L(v):
    return "[" + ", ".join(f"{x:.17g}" for x in v) + "]"


def scene(Rm, kind, gap, g1, g2):
    o = np.array([0.3, -0.7, 1.1])
    X = lambda v: Rm @ np.array(v, float)
    P = lambda v: o + X(v)
    plate = (f"  - {{name: plate, type: rectangle, origin: {L(P([-2, -2, 0]))}, u: {L(X([4, 0, 0]))}, "
             f"v: {L(X([0, 4, 0]))}, patches: {g1}}}\n")
    if kind == "sphere":
        body = (f"  - {{name: b, type: sphere, center: {L(P([0.2, 0.1, 0.5 + gap]))}, radius: 0.5, "
                f"axis: {L(X([0, 0, 1]))}, ref: {L(X([1, 0, 0]))}, patches: {g2}}}\n")
    elif kind == "cone":  # radii 1 -> 0.5 over 2: a generator along the plate
        k = -0.25
        s = k / np.sqrt(1 + k * k)
        c = np.sqrt(1 - s * s)
        body = (f"  - {{name: b, type: cone, center: {L(P([0, 0, c + gap]))}, axis: {L(X([c, 0, s]))}, "
                f"ref: {L(X([0, 1, 0]))}, base_radius: 1, top_radius: 0.5, height: 2, patches: {g2}}}\n")
    elif kind == "disk":  # standing on its rim
        body = (f"  - {{name: b, type: disk, center: {L(P([0.1, 0.2, 0.7 + gap]))}, normal: {L(X([0, 1, 0]))}, "
                f"radius: 0.7, ref: {L(X([1, 0, 0]))}, patches: {g2}}}\n")
    else:  # tube: an open cylinder standing on its end
        body = (f"  - {{name: b, type: cylinder, center: {L(P([0.1, 0.2, gap]))}, axis: {L(X([0, 0, 1]))}, "
                f"radius: 0.6, height: 1, ref: {L(X([1, 0, 0]))}, patches: {g2}}}\n")
    return "surfaces:\n" + plate + body


def run(vfsolve, folder, yaml_text, tol):
    path = os.path.join(folder, "s.yaml")
    with open(path, "w") as f:
        f.write(f"solver: {{tolerance: {tol}, enforce: none}}\n" + yaml_text)
    out = os.path.join(folder, "s.h5")
    start = time.time()
    p = subprocess.run([vfsolve, "run", path, "-o", out, "--threads", "2", "-q"], capture_output=True, text=True)
    if p.returncode:
        sys.exit(f"vfsolve failed: {p.stderr[-400:]}")
    with h5py.File(out, "r") as f:
        A = f["patches/area"][()]
        E = f["error_estimates"][()]
        n0 = int(f["surfaces/patch_count"][0])
        est = (A[n0:, None] * E[n0:, :n0]).sum() / A[n0:].sum()  # F(body -> plate)'s, area-weighted
        return f["surface_view_factors"][1, 0], est, time.time() - start, f["view_factors"][()], E


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kinds", nargs="*", default=["sphere", "cone", "disk", "tube"])
    ap.add_argument("--vfsolve", default=os.path.join(HERE, "..", "build", "vfsolve"))
    args = ap.parse_args()
    bad = 0
    with tempfile.TemporaryDirectory() as folder:
        for kind in args.kinds:
            for gap in (1e-3, 0.0):
                for g1, g2 in (([1, 1], [1, 1]), ([2, 3], [3, 4])):
                    for tol in (1e-6, 1e-8):
                        a = run(args.vfsolve, folder, scene(np.eye(3), kind, gap, g1, g2), tol)
                        b = run(args.vfsolve, folder, scene(R, kind, gap, g1, g2), tol)
                        d = abs(a[0] - b[0])
                        beyond = int((np.abs(a[3] - b[3]) > a[4] + b[4] + 1e-15).sum())
                        ok = d <= a[1] + b[1] and beyond == 0
                        bad += not ok
                        print(f"{kind:6} gap {gap:g} {g1}/{g2} tol {tol:g}: F {a[0]:.12f} / {b[0]:.12f} "
                              f"apart {d:.1e}, estimates {a[1]:.1e} / {b[1]:.1e}, {a[2]:.1f} / {b[2]:.1f} s, "
                              f"entries apart beyond both estimates: {beyond} {'ok' if ok else 'INCONSISTENT'}",
                              flush=True)
    print(f"{bad} inconsistent")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
