#!/usr/bin/python3
"""Discharge with air against the granular discharge of the same bed.

Reads postProcessing/discharge/<t>/discharge.dat of both cases (columns:
time, discharged per phase, discharged total, in domain per phase), fits a
straight line to each run's discharged mass where the flow is steady
(t >= tMin after the opening, discharged mass below 80 % of the bed) over
the time window both runs cover (up to tMax if given), and reports the
rates and their ratio.

usage: compareDischarge.py airCase granularCase [--tMin s] [--tMax s]
Writes <airCase>/hopperWithAir.png and <airCase>/hopperWithAir_summary.txt;
exit status 1 on unreadable input (not on a short run: it says so).
"""
import argparse
import glob
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_discharge(case):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "discharge",
                                          "*", "discharge.dat")))
    if not files:
        sys.exit("compareDischarge.py: no discharge.dat in " + case)
    rows = {}
    for f in files:
        for line in open(f):
            if line.strip() and not line.startswith("#"):
                v = [float(x) for x in line.split()]
                rows[v[0]] = v
    a = np.array([rows[t] for t in sorted(rows)])
    # time, discharged total, in domain (one phase: columns 0, 2, 3)
    return a[:, 0], a[:, 2], a[:, 3]


def fit(t, m, bed, t0, t1):
    sel = (t >= t0) & (t <= t1) & (m < 0.8*bed)
    if sel.sum() < 5:
        return None
    rate, m0 = np.polyfit(t[sel], m[sel], 1)
    return rate, m0, t[sel][0], t[sel][-1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("air")
    ap.add_argument("granular")
    ap.add_argument("--tMin", type=float, default=0.15)
    ap.add_argument("--tMax", type=float, default=1e30,
                    help="end of the fit (default: the shorter run's end)")
    args = ap.parse_args()
    ta, ma, na = read_discharge(args.air)
    tg, mg, ng = read_discharge(args.granular)
    bed = na[0] + ma[0]
    t1 = min(ta[-1], tg[-1], args.tMax)
    fa = fit(ta, ma, bed, args.tMin, t1)
    fg = fit(tg, mg, bed, args.tMin, t1)

    lines = ["hopperWithAir: discharge of the same settled bed (%.3f g) with "
             "and without air" % (1e3*bed),
             "steady part: t >= %.3f s after the opening, below 80 %% of the "
             "bed, up to %.3f s" % (args.tMin, t1)]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for t, m, f, label, c in ((tg, mg, fg, "granular (no gas)", "tab:blue"),
                              (ta, ma, fa, "with air (twoWay)", "tab:red")):
        ax.plot(t, 1e3*m, color=c, lw=2, label=label)
        if f:
            tt = np.array([f[2], f[3]])
            ax.plot(tt, 1e3*(f[0]*tt + f[1]), "k--", lw=1)
            ax.annotate("%.3f g/s" % (1e3*f[0]), (tt.mean(),
                        1e3*(f[0]*tt.mean() + f[1])), textcoords="offset points",
                        xytext=(-60 if c == "tab:red" else 10, 10), color=c)
            lines.append("%-18s rate %.4f g/s (fit over %.3f-%.3f s)"
                         % (label, 1e3*f[0], f[2], f[3]))
        else:
            lines.append("%-18s no steady part (run too short)" % label)
    if fa and fg:
        lines.append("ratio with air / granular: %.3f (air slows the "
                     "discharge by %.1f %%)" % (fa[0]/fg[0],
                                                100*(1 - fa[0]/fg[0])))
        ax.text(0.98, 0.04, "with air / granular = %.3f" % (fa[0]/fg[0]),
                transform=ax.transAxes, ha="right", fontsize=12,
                bbox=dict(fc="white", ec="0.6"))
    ax.set_xlabel("time after the opening [s]")
    ax.set_ylabel("discharged mass [g]")
    ax.set_title("0.68 mm glass beads, 5 mm outlet: discharge with and "
                 "without air")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(args.air, "hopperWithAir.png"), dpi=120)
    out = os.path.join(args.air, "hopperWithAir_summary.txt")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join("compareDischarge.py: " + l for l in lines))
    print("compareDischarge.py: plot " + os.path.join(args.air,
                                                      "hopperWithAir.png"))


if __name__ == "__main__":
    main()
