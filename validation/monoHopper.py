#!/usr/bin/python3
"""Gather the monodisperse verification hopper (validation/Allrun monoHopper).

Reads every finished run <outDir>/mono_<k>/ (monoHopper.info, monoHopper.done,
the discharge record, discharge_summary.json of plotDischarge.py, the
solver logs, a checkpoint for the DEM step, the cloud at the opening) and reports, per replicate and
over the replicates:
  - the mass discharged against the time after the opening (one plot, every
    replicate), the steady rate (straight line over 20-80 % of the bed's
    mass), the time to 99 % discharged, the settled bulk density;
  - the cost: particle-steps (the bead count integrated over time over the
    DEM step), the wall and CPU time of the solver runs and the processors,
    beside the reference's 5.44 CPU hours on 8 cores for this hopper.
Criteria (non-zero exit when not met): every replicate discharges 99 % of
its bed before its end time, and every replicate's steady rate is within
5 % of the replicates' mean.

Writes <outDir>/monoHopper.png and monoHopper_summary.txt (printed too).

usage: monoHopper.py outDir
exit status: 0 the criteria met, 1 a criterion failed, 2 no finished run
"""
import glob
import json
import math
import os
import sys

import h5py
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "tutorials", "common"))
from plotDischarge import read_discharge   # noqa: E402
from seedHopper import logCost              # noqa: E402

REFERENCE_CPU_HOURS, REFERENCE_CORES = 5.44, 8
RATE_SPREAD = 0.05


def readInfo(run):
    info = dict(l.strip().partition(" ")[::2]
                for l in open(os.path.join(run, "monoHopper.info")))
    for key in ("openTime", "endTime"):
        info[key] = float(info[key])
    return info


def demStep(run):
    """The DEM step, from the run's latest checkpoint."""
    files = glob.glob(os.path.join(run, "checkpoints", "demState_*.h5"))
    f = max(files, key=lambda f: float(f.rsplit("_", 1)[1][:-3]))
    with h5py.File(f, "r") as h:
        return float(h.attrs["deltaT"])


def beadsAt(run, t):
    """Beads in the cloud written at time t (its VTK frame)."""
    import xml.etree.ElementTree as ET
    import vtk
    pvd = os.path.join(run, "VTK", "demCloud.pvd")
    for ds in ET.parse(pvd).getroot().iter("DataSet"):
        if abs(float(ds.get("timestep")) - t) < 1e-9:
            f = ds.get("file")
            r = (vtk.vtkXMLPPolyDataReader() if f.endswith(".pvtp")
                 else vtk.vtkXMLPolyDataReader())
            r.SetFileName(os.path.join(run, "VTK", f))
            r.Update()
            return r.GetOutput().GetNumberOfPoints()
    sys.exit("monoHopper.py: no cloud written at %g s in %s" % (t, run))


def gather(run):
    info = readInfo(run)
    header, data = read_discharge(run)
    t = data[:, 0]
    itot = header.index("discharged_total")
    mdis, mdom = data[:, itot], data[:, itot + 1:].sum(axis=1)
    m0 = mdis[-1] + mdom[-1]
    after = t >= info["openTime"] - 1e-9
    reach = after & (mdis >= 0.99*m0)
    summ = json.load(open(os.path.join(run, "discharge_summary.json")))
    dt = demStep(run)
    nBeads = beadsAt(run, info["openTime"])
    n = mdom/(m0/nBeads)
    wall, cpu, procs = logCost(run)
    return dict(
        run=run, info=info, t=t[after] - info["openTime"], dis=mdis[after],
        m0=m0, rate=summ.get("rate", float("nan")),
        bulk=summ.get("bulkDensity", float("nan")),
        t99=float(t[np.argmax(reach)] - info["openTime"]) if reach.any()
        else float("nan"),
        nBeads=nBeads, deltaT=dt,
        # The bead count integrated over the record; before its first
        # row (if it starts late) at that row's count, an upper bound
        particleSteps=float((n[0]*t[0] + np.sum(0.5*(n[1:] + n[:-1])
                                                * np.diff(t)))/dt),
        wall=wall, cpu=cpu, procs=procs)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    lines = ["monoHopper.py: %s" % os.path.abspath(out)]
    runs = []
    for info in sorted(glob.glob(os.path.join(out, "mono_*", "monoHopper.info")),
                       key=lambda f: int(f.split(os.sep)[-2].split("_")[1])):
        run = os.path.dirname(info)
        if os.path.isfile(os.path.join(run, "monoHopper.done")):
            runs.append(gather(run))
        else:
            ckpts = glob.glob(os.path.join(run, "checkpoints", "demState_*.h5"))
            tl = max([float(f.rsplit("_", 1)[1][:-3]) for f in ckpts], default=0)
            lines.append("%s: not finished (latest checkpoint %g s of %g s)"
                         % (os.path.basename(run), tl, readInfo(run)["endTime"]))
    if not runs:
        lines.append("no finished run")
        print("\n".join(lines))
        sys.exit(2)

    ok = True
    rates = np.array([r["rate"] for r in runs])
    mean = float(np.nanmean(rates))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for r in runs:
        i = r["info"]
        name = os.path.basename(r["run"])
        ax.plot(r["t"], 1e3*r["dis"], label="%s (seed %s): %.4g g/s"
                % (name, i["seed"], 1e3*r["rate"]))
        lines.append(
            "%s: %s size, seed %s, %d beads, DEM step 1/%s of the collision "
            "time (%.3g s)" % (name, i["size"], i["seed"], r["nBeads"],
                               i["collisionTimeRatio"], r["deltaT"]))
        lines.append(
            "    steady rate (20-80 %% fit) %.4g g/s, 99 %% discharged %.3f s "
            "after the opening at %.3g s, settled bulk density %.0f kg/m3"
            % (1e3*r["rate"], r["t99"], i["openTime"], r["bulk"]))
        lines.append(
            "    cost: %.3g particle-steps; solver wall %.0f s, CPU (rank 0) "
            "%.0f s on %s processor(s): %.3g CPU hours in all"
            % (r["particleSteps"], r["wall"], r["cpu"],
               "/".join(map(str, r["procs"])),
               r["cpu"]*max(r["procs"])/3600))
        done = np.isfinite(r["t99"])
        ok = ok and done
        lines.append("    discharged 99 %% before the end (%.3g s): %s"
                     % (i["endTime"], "ok" if done else "FAILED"))
    for r in runs:
        close = abs(r["rate"]/mean - 1) <= RATE_SPREAD
        ok = ok and close
        lines.append("%s: rate %.4g g/s within %.0f %% of the mean %.4g g/s "
                     "(%+.2f %%): %s" % (os.path.basename(r["run"]),
                                         1e3*r["rate"], 100*RATE_SPREAD,
                                         1e3*mean, 100*(r["rate"]/mean - 1),
                                         "ok" if close else "FAILED"))
    sd = float(np.nanstd(rates, ddof=1)) if len(runs) > 1 else 0.0
    cpuHours = [r["cpu"]*max(r["procs"])/3600 for r in runs]
    lines.append("replicates: %d; steady rate mean %.4g g/s, sd %.2g g/s "
                 "(%.2f %%)" % (len(runs), 1e3*mean, 1e3*sd, 100*sd/mean))
    lines.append("cost per run: %.3g CPU hours (mean of the replicates; "
                 "the reference: %.2f CPU hours on %d cores)"
                 % (np.mean(cpuHours), REFERENCE_CPU_HOURS, REFERENCE_CORES))
    ax.set_xlabel("time after the opening [s]")
    ax.set_ylabel("mass discharged [g]")
    ax.set_title("Monodisperse verification hopper: %d replicate(s), "
                 "mean rate %.4g g/s" % (len(runs), 1e3*mean))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out, "monoHopper.png")
    fig.savefig(png, dpi=120)
    lines.append("plot: %s" % os.path.abspath(png))
    summary = os.path.join(out, "monoHopper_summary.txt")
    with open(summary, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("monoHopper.py: summary %s; %s"
          % (summary, "criteria met" if ok else "criteria FAILED"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
