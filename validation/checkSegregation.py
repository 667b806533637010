#!/usr/bin/python3
"""Segregation check of the bidisperse hopper cases.

Reads the segregation tables of the mixed and layered runs and checks the
shapes the reference study reports:
  mixed:   "near 1 for most of the discharge": at least 60 % of the
           samples within 0.2 of 1; "rising at the end": the last sample
           above 1.2 and above the median;
  layered: gamma_f^N < 0.2 in the first sample (the coarse core drains
           first); a maximum above 1 after gamma_bar 0.3; the last sample
           below that maximum (falling at the end).
Draws both curves in <mixed>/../segregation.png.

usage: checkSegregation.py mixedCase layeredCase   exit status 1 on failure
"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load(case):
    f = os.path.join(case, "segregation_table.txt")
    rows = [l.split() for l in open(f) if l.strip() and l[0] != "#"]
    if len(rows) < 5:
        print("checkSegregation.py: FAILED: %s has %d samples" % (f, len(rows)))
        sys.exit(1)
    return np.array(rows, dtype=float)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    mixed, layered = load(sys.argv[1]), load(sys.argv[2])
    checks = []
    near = np.mean(np.abs(mixed[:, 1] - 1) <= 0.2)
    checks.append(("mixed: %.0f %% of the samples within 0.2 of 1 (>= 60 %%)"
                   % (100*near), near >= 0.6))
    med = np.median(mixed[:, 1])
    checks.append(("mixed: last sample %.3f > 1.2 and > the median %.3f"
                   % (mixed[-1, 1], med),
                   mixed[-1, 1] > 1.2 and mixed[-1, 1] > med))
    checks.append(("layered: first sample %.3f < 0.2" % layered[0, 1],
                   layered[0, 1] < 0.2))
    late = layered[:, 0] > 0.3
    peak = layered[late, 1].max()
    checks.append(("layered: maximum %.3f > 1 after gamma_bar 0.3" % peak,
                   peak > 1))
    checks.append(("layered: last sample %.3f below the maximum"
                   % layered[-1, 1], layered[-1, 1] < peak))

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(mixed[:, 0], mixed[:, 1], "o-", label="mixed")
    ax.plot(layered[:, 0], layered[:, 1], "s-", label="layered")
    ax.axhline(1, color="grey", lw=0.8)
    ax.set_xlabel(r"$\bar\gamma$")
    ax.set_ylabel(r"$\gamma_f^N$")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(os.path.dirname(os.path.abspath(sys.argv[1])),
                       "segregation.png")
    fig.savefig(png, dpi=120)
    ok = all(c[1] for c in checks)
    for msg, good in checks:
        print("checkSegregation.py: %s: %s" % (msg, "ok" if good else "FAILED"))
    print("checkSegregation.py: plot " + png)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
