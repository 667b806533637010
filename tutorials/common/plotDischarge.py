#!/usr/bin/python3
"""Discharge of a hopper tutorial: mass against time, steady rate, Beverloo.

Reads postProcessing/discharge/<t>/discharge.dat (columns: time,
discharged per phase, discharged total, in domain per phase), fits a
straight line to the discharged mass over 20-80 % of the discharged total,
and compares the rate with Beverloo's correlation
    W = C rho_b sqrt(g) (D0 - k d)^(5/2),  C = 0.58, k = 1.5,
rho_b the bulk density of the settled bed measured from the cloud written
at the opening time (solids fraction in a probe sphere of radius 4 d on the
axis at the bed's median height).

usage: plotDischarge.py caseDir [--openTime t] [--D0 m] [--d m] [--rhoS kg/m3]
Writes <case>/discharge.png and <case>/discharge_summary.txt.
"""
import argparse
import glob
import json
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_discharge(case):
    """The discharge record, one file per start of the run
    (postProcessing/discharge/<start time>/): a run continued from a
    checkpoint supersedes the rows of the earlier parts after its start."""
    files = glob.glob(os.path.join(case, "postProcessing", "discharge",
                                   "*", "discharge.dat"))
    if not files:
        sys.exit("plotDischarge.py: no postProcessing/discharge/*/discharge.dat")
    files.sort(key=lambda f: float(f.split(os.sep)[-2]))
    header, rows = None, []
    for f in files:
        start = float(f.split(os.sep)[-2])
        rows = [r for r in rows if r[0] <= start]
        with open(f) as fh:
            for line in fh:
                if line.startswith("#"):
                    header = line[1:].split()
                elif line.strip():
                    rows.append([float(v) for v in line.split()])
    return header, np.array(rows)


def bulk_density(case, open_time, d, rho_s):
    """Solids fraction in a probe sphere of the settled bed, times rho_s."""
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        return None
    pvd = os.path.join(case, "VTK", "demCloud.pvd")
    if not os.path.isfile(pvd):
        return None
    import xml.etree.ElementTree as ET
    best = None
    for ds in ET.parse(pvd).getroot().iter("DataSet"):
        t = float(ds.get("timestep"))
        if t <= open_time + 1e-9 and (best is None or t > best[0]):
            best = (t, ds.get("file"))
    if best is None:
        return None
    # A parallel run writes one .pvtp (a piece per processor) per frame
    r = (vtk.vtkXMLPPolyDataReader() if best[1].endswith(".pvtp")
         else vtk.vtkXMLPolyDataReader())
    r.SetFileName(os.path.join(case, "VTK", best[1]))
    r.Update()
    out = r.GetOutput()
    if out.GetNumberOfPoints() < 100:
        return None
    x = vtk_to_numpy(out.GetPoints().GetData())
    dia = vtk_to_numpy(out.GetPointData().GetArray("d"))
    zc = np.median(x[:, 2])
    rp = 4*d
    centre = np.array([0.0, 0.0, zc])
    inside = np.linalg.norm(x - centre, axis=1) < rp
    phi = np.sum(math.pi/6*dia[inside]**3)/(4/3*math.pi*rp**3)
    return rho_s*phi, phi, best[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--openTime", type=float, default=None)
    ap.add_argument("--D0", type=float, default=None, help="outlet diameter [m]")
    ap.add_argument("--d", type=float, default=None, help="particle diameter [m]")
    ap.add_argument("--rhoS", type=float, default=2500.0)
    a = ap.parse_args()

    header, data = read_discharge(a.case)
    t = data[:, 0]
    itot = header.index("discharged_total")
    mdis = data[:, itot]
    mdom = data[:, itot + 1:].sum(axis=1)
    lines = []
    summary = {}

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, 1e3*mdis, label="discharged")
    ax.plot(t, 1e3*mdom, label="in the hopper")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("mass [g]")

    total = mdis[-1] + mdom[-1]
    sel = (mdis >= 0.2*total) & (mdis <= 0.8*total)
    upper = 80
    if mdis[-1] < 0.8*total and mdis[-1] >= 0.5*total:
        # The run ended before 80 %: fit what there is above 20 %
        upper = int(100*mdis[-1]/total)
        lines.append("run ended at %d %% discharged: fit over 20-%d %%"
                     % (upper, upper))
    if np.count_nonzero(sel) >= 3:
        rate, c0 = np.polyfit(t[sel], mdis[sel], 1)
        ax.plot(t[sel], 1e3*(rate*t[sel] + c0), "k--",
                label="fit 20-%d %%: %.3g g/s" % (upper, 1e3*rate))
        lines.append("steady discharge rate (20-%d %% fit): %.6g kg/s"
                     % (upper, rate))
        summary["rate"] = rate
        if a.D0 and a.d:
            open_time = a.openTime if a.openTime is not None else t[0]
            bd = bulk_density(a.case, open_time, a.d, a.rhoS)
            if bd:
                rho_b, phi, tb = bd
                W = 0.58*rho_b*math.sqrt(9.81)*(a.D0 - 1.5*a.d)**2.5
                lines.append("bulk density at t = %g s: %.1f kg/m3 (solids "
                             "fraction %.3f)" % (tb, rho_b, phi))
                lines.append("Beverloo (C 0.58, k 1.5): %.6g kg/s; "
                             "simulated/Beverloo %.3f" % (W, rate/W))
                summary.update(bulkDensity=rho_b, solidsFraction=phi,
                               beverloo=W, ratio=rate/W)
    else:
        lines.append("discharge not reached 80 % of the mass: no steady rate")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(a.case, "discharge.png")
    fig.savefig(png, dpi=120)
    lines.append("plot: " + os.path.abspath(png))
    with open(os.path.join(a.case, "discharge_summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.case, "discharge_summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print("\n".join("plotDischarge.py: " + s for s in lines))


if __name__ == "__main__":
    main()
