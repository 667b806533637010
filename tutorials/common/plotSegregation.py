#!/usr/bin/python3
"""Segregation curve of a bidisperse hopper discharge.

Reads postProcessing/discharge/<t>/segregation.dat (columns gammaBar,
gammaF_N, sample mass [kg]; gammaF_N is the fines mass fraction of each
equal-mass sample of the discharged stream over the fines mass fraction of
the initial packing, gammaBar the mass discharged up to the end of the
sample over the initial mass) and the discharge record, and writes
<case>/segregation.png and <case>/segregation_table.txt.

usage: plotSegregation.py caseDir
"""
import glob
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def newest(case, name):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "discharge",
                                          "*", name)),
                   key=lambda f: float(f.split(os.sep)[-2]))
    return files[-1] if files else None


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    case = sys.argv[1]
    seg = newest(case, "segregation.dat")
    rows = []
    if seg:
        rows = [l.split() for l in open(seg) if l.strip() and l[0] != "#"]
    table = os.path.join(case, "segregation_table.txt")
    fig, ax = plt.subplots(figsize=(6, 4))
    if rows:
        data = np.array(rows, dtype=float)
        ax.plot(data[:, 0], data[:, 1], "o-", label="simulation")
        np.savetxt(table, data, header="gammaBar gammaF_N sampleMass[kg]")
        msg = "%d samples, gamma_f^N from %.3f to %.3f" % (
            len(data), data[:, 1].min(), data[:, 1].max())
    else:
        open(table, "w").write("# no discharge yet\n")
        msg = "no discharge yet (run cut short?)"
    ax.axhline(1.0, color="grey", lw=0.8)
    ax.set_xlim(0, 1)
    ax.set_xlabel(r"discharged mass fraction $\bar\gamma$")
    ax.set_ylabel(r"normalised fines fraction $\gamma_f^N$")
    ax.set_title(os.path.basename(os.path.abspath(case)))
    ax.grid(alpha=0.3)
    if rows:
        ax.legend()
    fig.tight_layout()
    png = os.path.join(case, "segregation.png")
    fig.savefig(png, dpi=120)
    print("plotSegregation.py: %s; plot %s, table %s"
          % (msg, os.path.abspath(png), os.path.abspath(table)))


if __name__ == "__main__":
    main()
