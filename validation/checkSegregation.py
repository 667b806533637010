#!/usr/bin/python3
"""Segregation check of the bidisperse hopper cases.

Reads the segregation tables of the mixed and layered runs and checks the
shapes the reference study reports (mixedChecks, layeredChecks):
  mixed:   "near 1 for most of the discharge": at least 60 % of the
           samples within 0.2 of 1; "rising at the end": the last sample
           above 1.2 and above the median;
  layered: gamma_f^N < 0.2 in the first sample (the coarse core drains
           first); a maximum above 1 after gamma_bar 0.3; the last sample
           below that maximum (falling at the end).
validation/seedHopper.py applies the same functions to the mean curve of
its replicates, and also the acceptance of the full-size study (issue 14,
mixedAcceptance, layeredAcceptance):
  mixed:   at least 60 % of the bins within 0.2 of 1, the last above 1.2;
  layered: below 0.1 over the first 10 % of gamma_bar, a maximum above
           1.3, and a fall of at least 0.3 from that maximum before the end.
Each function takes a curve (rows gamma_bar, gamma_f^N, ...) and returns a
list of (message, passed).
Draws both curves in <mixed>/../segregation.png.

usage: checkSegregation.py mixedCase layeredCase   exit status 1 on failure
"""
import os
import sys

import numpy as np


def load(case):
    f = os.path.join(case, "segregation_table.txt")
    rows = [l.split() for l in open(f) if l.strip() and l[0] != "#"]
    if len(rows) < 5:
        print("checkSegregation.py: FAILED: %s has %d samples" % (f, len(rows)))
        sys.exit(1)
    return np.array(rows, dtype=float)


def mixedChecks(mixed):
    """The reference's mixed shape: near 1, rising at the end."""
    near = np.mean(np.abs(mixed[:, 1] - 1) <= 0.2)
    med = np.median(mixed[:, 1])
    return [
        ("mixed: %.0f %% of the samples within 0.2 of 1 (>= 60 %%)"
         % (100*near), near >= 0.6),
        ("mixed: last sample %.3f > 1.2 and > the median %.3f"
         % (mixed[-1, 1], med), mixed[-1, 1] > 1.2 and mixed[-1, 1] > med)]


def layeredChecks(layered):
    """The reference's layered shape: zero, rising, falling at the end."""
    checks = [("layered: first sample %.3f < 0.2" % layered[0, 1],
               layered[0, 1] < 0.2)]
    late = layered[:, 0] > 0.3
    if not late.any():
        return checks + [("layered: no sample after gamma_bar 0.3", False)]
    peak = layered[late, 1].max()
    return checks + [
        ("layered: maximum %.3f > 1 after gamma_bar 0.3" % peak, peak > 1),
        ("layered: last sample %.3f below the maximum" % layered[-1, 1],
         layered[-1, 1] < peak)]


def mixedAcceptance(mixed):
    """Issue 14's acceptance for the mixed bed (per gamma_bar bin)."""
    near = np.mean(np.abs(mixed[:, 1] - 1) <= 0.2)
    return [
        ("mixed: %.0f %% of the bins within 0.2 of 1 (>= 60 %%)"
         % (100*near), near >= 0.6),
        ("mixed: last bin %.3f > 1.2" % mixed[-1, 1], mixed[-1, 1] > 1.2)]


def layeredAcceptance(layered):
    """Issue 14's acceptance for the layered bed (per gamma_bar bin)."""
    first = layered[:, 0] <= 0.1 + 1e-9
    if not first.any():
        first = np.arange(len(layered)) == 0
    start = layered[first, 1].max()
    ipeak = int(np.argmax(layered[:, 1]))
    peak = layered[ipeak, 1]
    fall = peak - layered[ipeak:, 1].min()
    return [
        ("layered: gamma_f^N at most %.3f over gamma_bar <= 0.1 (< 0.1)"
         % start, start < 0.1),
        ("layered: maximum %.3f at gamma_bar %.2f (> 1.3)"
         % (peak, layered[ipeak, 0]), peak > 1.3),
        ("layered: fall of %.3f from the maximum before the end (>= 0.3)"
         % fall, fall >= 0.3)]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    mixed, layered = load(sys.argv[1]), load(sys.argv[2])
    checks = mixedChecks(mixed) + layeredChecks(layered)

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
