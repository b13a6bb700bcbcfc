#!/usr/bin/python3
"""A pipe (radius 0.5, length 2) lying on a disk (radius 3) along the chord
0.7 from its centre, turned by each angle about the disk's axis (one patch
each): F(pipe -> disk) against the long-double reference of
tests/pipe_on_disk_reference.h, with its estimate, hard pairs, evaluations and
CPU time (docs/accuracy.md, "acc-10p").

Usage: scripts/pipe_on_disk_sweep.py BINARY TOLS ANGLES
  e.g. scripts/pipe_on_disk_sweep.py build/vfsolve 1e-6,1e-8 0,15,73,120
"""
import math
import os
import re
import subprocess
import sys
import tempfile

import h5py

REFERENCE = 0.433565685885609328


def scene(deg, tol):
    a = math.radians(deg)
    ca, sa = math.cos(a), math.sin(a)
    return (f"solver: {{tolerance: {tol}, enforce: none}}\nsurfaces:\n"
            "  - {name: plate, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 3, ref: [1, 0, 0]}\n"
            f"  - {{name: pipe, type: cylinder, center: [{-0.7 * sa - ca!r}, {0.7 * ca - sa!r}, 0.5], "
            f"axis: [{ca!r}, {sa!r}, 0], radius: 0.5, height: 2, ref: [0, 0, 1]}}\n")


def run(binary, deg, tol, work):
    yaml, h5, t = (os.path.join(work, n) for n in ("s.yaml", "x.h5", "time"))
    with open(yaml, "w") as f:
        f.write(scene(deg, tol))
    out = subprocess.run(["/usr/bin/time", "-f", "%U", "-o", t, binary, "run", yaml, "-o", h5, "--threads", "1"],
                         capture_output=True, text=True).stdout
    with h5py.File(h5, "r") as f:  # entry (pipe -> disk) and its own estimate
        F = float(f["view_factors"][1, 0])
        est = float(f["error_estimates"][1, 0])
    hard = re.search(r"(\d+) hard", out)
    evals = re.search(r"(\S+) kernel evaluations", out).group(1)
    err = abs(F - REFERENCE)
    verdict = "OK" if err <= est <= tol else ("UNDER" if err > est else "UNCERTIFIED")
    cpu = open(t).read().split()[-1]
    print(f"a={deg:>5} tol={tol:g}: err {err:.2g} est {est:.3g} hard {hard.group(1) if hard else 0} "
          f"evals {evals} cpu {cpu} s {verdict}", flush=True)


def main():
    binary, tols, angles = sys.argv[1], sys.argv[2].split(","), sys.argv[3].split(",")
    with tempfile.TemporaryDirectory() as work:
        for tol in map(float, tols):
            for deg in map(float, angles):
                run(binary, deg, tol, work)


if __name__ == "__main__":
    main()
