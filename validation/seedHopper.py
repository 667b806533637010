#!/usr/bin/python3
"""Gather the seed-hopper study (validation/Allrun seedHopper).

Reads every finished run <outDir>/<config>_<k>/ (seedHopper.info, written
when the run was set up; seedHopper.done, written after its own
post-processing) through its record (below), and the records in
recordsDir of runs not in outDir (runs of earlier sessions or other
machines: the study is run in pieces), and, for each configuration
(mixed, layered, mixedHalf, layeredHalf, ...) over its replicates:
  - gamma_f^N per gamma_bar bin (20 bins of 0.05; a sample is binned by
    the middle of its mass range, several in a bin (a run not discharged
    to the end) mass-weighted): a box plot over the replicates (one
    replicate: its points), the mean curve, and a table of the scatter
    per bin (n, mean, standard deviation, min, quartiles, max);
  - the mass discharged against the time after the opening, with the
    steady rate of each replicate from a straight line over 20-80 % of
    the discharged mass;
  - the times: the inflow's end (the inserted mass reaches its final
    value), the settling (from there to the opening) and the discharge
    (from the opening to 99 % of the bed discharged);
  - the settled bed (settled.h5, the checkpoint at the opening): bulk
    density in a probe sphere of radius 4 mean coarse diameters on the
    axis at the bed's median height, and the fines fraction (normalised
    by the bed's) against the normalised radius r/R(z) (5 rings of equal
    area, above the outlet tube) and against the height (10 slabs);
  - the cost: particle-steps (the particle count integrated over time
    over the DEM step), the wall and CPU time of the solver runs and the
    processors (from the logs).
The criteria of checkSegregation.py (its functions, on the mean curve):
the reference's shapes and issue 14's acceptance. Runs set up but not
finished are listed with their latest checkpoint.

A run's record (<config>_<k>.json, written by --record) holds all of the
above that the gathering needs from the run (its info, the gamma_f^N
samples, the discharge curve, the settled bed's figures, the cost): a
few tens of kB in place of the run's gigabytes, so that finished runs can
be kept (validation/results/seedHopper) and gathered with later ones.

Writes <outDir>/seedHopper_<config>.png, seedHopper_<config>.txt (the
bins) and seedHopper_summary.txt (everything, printed too).

usage: seedHopper.py outDir [recordsDir]
       seedHopper.py --record runDir recordFile
exit status: 0 the criteria met, 1 a criterion failed, 2 no finished run
"""
import glob
import json
import math
import os
import re
import sys
import warnings

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "tutorials", "common"))
sys.path.insert(0, os.path.join(here, "..", "tools", "python"))
import checkSegregation          # noqa: E402
from demCheckpoint import load   # noqa: E402
from plotDischarge import read_discharge   # noqa: E402
from plotSegregation import newest          # noqa: E402

NBINS = 20
# The hopper of the tutorials (makeHopper 0.125 0.125 0.035 0.025 0.013)
R_TUBE, L_TUBE, R_CYL, H_CONE = 0.0125, 0.013, 0.0625, 0.035


def hopperRadius(z):
    """Radius of the hopper at height z [m]."""
    s = np.clip((z - L_TUBE)/H_CONE, 0, 1)
    return R_TUBE + s*(R_CYL - R_TUBE)


def readInfo(run):
    info = {}
    for line in open(os.path.join(run, "seedHopper.info")):
        key, _, value = line.strip().partition(" ")
        info[key] = value.strip()
    for key in ("finesMass", "coarseMass", "openTime", "endTime"):
        info[key] = float(info[key])
    # The DEM step as 1/ratio of the collision time (runs started before
    # runSeedHopper's -ratio ran at the tutorials' 50)
    info["collisionTimeRatio"] = int(info.get("collisionTimeRatio", 50))
    # The gate's opening (runSeedHopper: "gateOpens <t> settled|deadline");
    # openTime is its deadline
    info["deadline"] = info["openTime"]
    info["openedBy"] = "deadline"
    if "gateOpens" in info:
        t, _, by = info["gateOpens"].partition(" ")
        info["openTime"], info["openedBy"] = float(t), by.strip()
    return info


def readSegregation(run):
    """Rows gamma_bar, gamma_f^N, sample mass and the initial mass M0."""
    f = newest(run, "segregation.dat")
    if f is None:
        return None, None
    m0 = None
    rows = []
    for line in open(f):
        if line.startswith("#"):
            m = re.search(r"initial mass ([0-9.eE+-]+) kg", line)
            if m:
                m0 = float(m.group(1))
        elif line.strip():
            rows.append([float(v) for v in line.split()])
    return (np.array(rows) if rows else None), m0


def logCost(run):
    """Wall and CPU seconds (rank 0) and processors of every solver run."""
    wall = cpu = 0.0
    procs = set()
    for f in glob.glob(os.path.join(run, "log.dpmHopperFoam*")):
        text = open(f, errors="replace").read()
        times = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = "
                           r"([0-9.eE+-]+) s", text)
        if times:
            cpu += float(times[-1][0])
            wall += float(times[-1][1])
        m = re.search(r"^nProcs\s*:\s*(\d+)", text, re.M)
        procs.add(int(m.group(1)) if m else 1)
    return wall, cpu, sorted(procs)


def settledBed(run):
    """Bulk density, radial and axial fines profiles of settled.h5."""
    c = load(os.path.join(run, "settled.h5"))
    p = c["particles"]
    names = list(c["phases"]["name"])
    rho = np.asarray(c["phases"]["density"], dtype=float)
    x, d, ph = p["x"], p["d"], p["phase"]
    vol = math.pi/6*d**3
    mass = rho[ph]*vol
    fines = ph == names.index("fines")
    coarse = ph == names.index("coarse")
    phiF = mass[fines].sum()/mass.sum()
    out = {"n": len(d), "deltaT": float(c["attrs"]["deltaT"]),
           "time": float(c["attrs"]["time"]),
           "meanMass": {n: float(mass[ph == i].mean()) if np.any(ph == i)
                        else float("nan") for i, n in enumerate(names)}}
    # Bulk density: a probe sphere on the axis at the median height
    rp = 4*d[coarse].mean() if coarse.any() else 4*d.mean()
    zc = max(np.median(x[:, 2]), rp)
    inside = np.linalg.norm(x - np.array([0, 0, zc]), axis=1) < rp
    probe = 4/3*math.pi*rp**3
    out.update(probeRadius=rp, probeZ=zc, solidsFraction=vol[inside].sum()/probe,
               bulkDensity=mass[inside].sum()/probe)
    # Fines fraction (normalised) against r/R(z) above the tube, by height
    r = np.hypot(x[:, 0], x[:, 1])
    above = x[:, 2] > L_TUBE
    rho_n = r/hopperRadius(x[:, 2])
    ring = np.minimum((rho_n**2*5).astype(int), 4)
    radial = []
    for j in range(5):
        sel = above & (ring == j)
        radial.append(mass[sel & fines].sum()/mass[sel].sum()/phiF
                      if mass[sel].sum() > 0 else np.nan)
    ztop = np.quantile(x[:, 2], 0.995)
    edges = np.linspace(0, ztop, 11)
    slab = np.clip(np.digitize(x[:, 2], edges) - 1, 0, 9)
    axial = []
    for j in range(10):
        sel = slab == j
        axial.append(mass[sel & fines].sum()/mass[sel].sum()/phiF
                     if mass[sel].sum() > 0 else np.nan)
    out.update(radialEdges=np.sqrt(np.arange(6)/5), radial=np.array(radial),
               axialEdges=edges, axial=np.array(axial), topZ=ztop)
    return out


def dischargeTimes(header, data, openTime, m0, bed):
    """Inflow end, settling, discharge time, steady rate, particle-steps."""
    t = data[:, 0]
    itot = header.index("discharged_total")
    mdis = data[:, itot]
    dom = data[:, itot + 1:]
    inserted = mdis + dom.sum(axis=1)
    res = {}
    done = inserted >= inserted[-1]*(1 - 1e-5)
    res["inflowEnd"] = float(t[np.argmax(done)])
    res["settle"] = openTime - res["inflowEnd"]
    after = t >= openTime - 1e-9
    dis = mdis - (mdis[after][0] if after.any() else 0)
    res["t"], res["discharged"] = t[after] - openTime, dis[after]
    reach = after & (dis >= 0.99*m0)
    res["discharge"] = float(t[np.argmax(reach)] - openTime) if reach.any() \
        else float("nan")
    res["left"] = float(dom[-1].sum())
    sel = after & (dis >= 0.2*m0) & (dis <= 0.8*m0)
    res["rate"] = float(np.polyfit(t[sel], dis[sel], 1)[0]) \
        if np.count_nonzero(sel) >= 3 else float("nan")
    # Particles in the domain: the mass of each phase over its mean mass
    phases = [h[len("inDomain_"):] for h in header[itot + 1:]]
    n = sum(dom[:, i]/bed["meanMass"][ph] for i, ph in enumerate(phases))
    res["particleSteps"] = float(np.sum(0.5*(n[1:] + n[:-1])*np.diff(t))
                                 / bed["deltaT"])
    return res


def binCurve(curve, m0):
    """gamma_f^N of each bin: of the samples whose mass is centred in it,
    mass-weighted (their fines over their mass); NaN where none is."""
    mid = curve[:, 0] - 0.5*curve[:, 2]/m0
    b = np.minimum((mid*NBINS).astype(int), NBINS - 1)
    mass = np.bincount(b, curve[:, 2], NBINS)
    fines = np.bincount(b, curve[:, 1]*curve[:, 2], NBINS)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(mass > 0, fines/mass, np.nan)


def runRecord(run):
    """What the gathering needs from a finished run, as a dict."""
    info = readInfo(run)
    curve, m0 = readSegregation(run)
    header, data = read_discharge(run)
    bed = settledBed(run)
    return dict(name=os.path.basename(os.path.abspath(run)), info=info,
                curve=curve, m0=m0, bed=bed,
                times=dischargeTimes(header, data, info["openTime"], m0, bed),
                cost=logCost(run))


def writeRecord(rec, f):
    """The record as JSON (arrays as lists)."""
    def plain(v):
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        if isinstance(v, (list, tuple, np.ndarray)):
            return [plain(x) for x in v]
        if isinstance(v, np.generic):
            return v.item()
        return v
    tmp = f + ".tmp"
    with open(tmp, "w") as out:
        json.dump(plain(rec), out, indent=0)
    os.replace(tmp, f)


def readRecord(f):
    """A record written by writeRecord, its lists as arrays again."""
    rec = json.load(open(f))
    if rec["curve"] is not None:
        rec["curve"] = np.array(rec["curve"], dtype=float)
    for key in ("radialEdges", "radial", "axialEdges", "axial"):
        rec["bed"][key] = np.array(rec["bed"][key], dtype=float)
    for key in ("t", "discharged"):
        rec["times"][key] = np.array(rec["times"][key], dtype=float)
    return rec


def gatherConfig(config, reps, out, lines):
    """Post-process the replicates (records) of one configuration."""
    for rep in reps:
        rep["bins"] = binCurve(rep["curve"], rep["m0"]) \
            if rep["curve"] is not None else np.full(NBINS, np.nan)
    B = np.array([r["bins"] for r in reps])
    centres = (np.arange(NBINS) + 0.5)/NBINS
    count = np.sum(~np.isnan(B), axis=0)
    have = count > 0
    with np.errstate(all="ignore"):
        mean = np.nanmean(np.where(have, B, 0), axis=0)
    mean[~have] = np.nan

    lines.append("")
    lines.append("== %s: %d finished replicate(s)" % (config, len(reps)))
    for r in reps:
        i, tm, b = r["info"], r["times"], r["bed"]
        wall, cpu, procs = r["cost"]
        lines.append(
            "  %s: %s size (%.0f g fines + %.0f g coarse), seeds %s, "
            "%d particles, DEM step 1/%d of the collision time"
            % (r["name"], i["size"], 1e3*i["finesMass"],
               1e3*i["coarseMass"], i["seeds"], b["n"],
               i["collisionTimeRatio"]))
        lines.append(
            "    inflow ends %.3f s, settles %.3f s, gate opens %.3f s (%s; "
            "deadline %.3f s), 99 %% discharged %.3f s after the opening, "
            "%.3g g left at the end"
            % (tm["inflowEnd"], tm["settle"], i["openTime"],
               "settled" if i["openedBy"] == "settled" else "its deadline",
               i["deadline"], tm["discharge"], 1e3*tm["left"]))
        lines.append(
            "    steady rate (20-80 %% fit) %.4g g/s; settled bed: bulk density "
            "%.0f kg/m3 (solids fraction %.3f, probe r %.1f mm at z %.1f mm), "
            "top %.1f mm" % (1e3*tm["rate"], b["bulkDensity"],
                             b["solidsFraction"], 1e3*b["probeRadius"],
                             1e3*b["probeZ"], 1e3*b["topZ"]))
        lines.append(
            "    cost: %.3g particle-steps; solver wall %.0f s, CPU (rank 0) "
            "%.0f s on %s processor(s); commit %s"
            % (tm["particleSteps"], wall, cpu, "/".join(map(str, procs)),
               i.get("commit", "not recorded")))
    rates = np.array([r["times"]["rate"] for r in reps])
    bulk = np.array([r["bed"]["bulkDensity"] for r in reps])
    lines.append("  steady rate: mean %.4g g/s, sd %.2g g/s; bulk density mean "
                 "%.0f kg/m3, sd %.1f" % (1e3*np.nanmean(rates),
                                          1e3*np.nanstd(rates, ddof=1)
                                          if len(reps) > 1 else 0,
                                          np.mean(bulk),
                                          np.std(bulk, ddof=1)
                                          if len(reps) > 1 else 0))
    radial = np.array([r["bed"]["radial"] for r in reps])
    axial = np.array([r["bed"]["axial"] for r in reps])
    lines.append("  settled fines fraction / bed's, rings r/R 0-0.45-0.63-"
                 "0.77-0.89-1 (mean): " + " ".join("%.3f" % v for v in
                                                   np.nanmean(radial, axis=0)))
    lines.append("  settled fines fraction / bed's, 10 slabs bottom to top "
                 "(mean): " + " ".join("%.3f" % v for v in
                                       np.nanmean(axial, axis=0)))

    # The table of the bins
    table = os.path.join(out, "seedHopper_%s.txt" % config)
    with open(table, "w") as f:
        f.write("# %s: gamma_f^N per gamma_bar bin over %d replicate(s) (%s)\n"
                % (config, len(reps),
                   ", ".join(sorted({r["info"]["size"] for r in reps}))))
        f.write("# binLow binHigh n mean sd min q1 median q3 max\n")
        for j in range(NBINS):
            v = B[~np.isnan(B[:, j]), j]
            if len(v) == 0:
                continue
            q = np.quantile(v, [0, 0.25, 0.5, 0.75, 1])
            f.write("%.2f %.2f %d %.4f %.4f %.4f %.4f %.4f %.4f %.4f\n"
                    % (j/NBINS, (j + 1)/NBINS, len(v), v.mean(),
                       v.std(ddof=1) if len(v) > 1 else 0, *q))
    lines.append("  bins: " + table)

    # The criteria on the mean curve
    ok = True
    mc = np.column_stack([centres[have], mean[have]])
    if len(mc) < 5:
        lines.append("  criteria: FAILED: %d bins with samples" % len(mc))
        ok = False
    else:
        kind = "mixed" if config.startswith("mixed") else "layered"
        checks = (checkSegregation.mixedChecks(mc)
                  + checkSegregation.mixedAcceptance(mc)) if kind == "mixed" \
            else (checkSegregation.layeredChecks(mc)
                  + checkSegregation.layeredAcceptance(mc))
        for msg, good in checks:
            lines.append("  %s: %s" % (msg, "ok" if good else "FAILED"))
            ok = ok and good

    # The figure
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    a = ax[0, 0]
    if len(reps) > 1:
        cols = [j for j in range(NBINS) if count[j] > 1]
        a.boxplot([B[~np.isnan(B[:, j]), j] for j in cols],
                  positions=centres[cols], widths=0.6/NBINS)
    for r in reps:
        a.plot(centres, r["bins"], ".", color="grey", ms=4)
    a.plot(centres, mean, "o-", color="C0", label="mean of %d" % len(reps))
    a.axhline(1, color="grey", lw=0.8)
    a.set_xlim(0, 1)
    a.set_xticks(np.linspace(0, 1, 6))
    a.set_xticklabels(["%.1f" % v for v in np.linspace(0, 1, 6)])
    a.set_xlabel(r"discharged mass fraction $\bar\gamma$")
    a.set_ylabel(r"$\gamma_f^N$")
    a.set_title("%s (%s): %s" % (config, ", ".join(sorted(
        {r["info"]["size"] for r in reps})), "criteria met" if ok
        else "criteria FAILED"))
    a.legend()
    a = ax[0, 1]
    for r in reps:
        tm = r["times"]
        a.plot(tm["t"], 1e3*tm["discharged"],
               label="%s: %.3g g/s" % (r["name"],
                                       1e3*tm["rate"]))
    a.set_xlabel("time after the opening [s]")
    a.set_ylabel("mass discharged [g]")
    a.legend(fontsize=8)
    a = ax[1, 0]
    for r in reps:
        e = r["bed"]["radialEdges"]
        a.step(e, np.append(r["bed"]["radial"], r["bed"]["radial"][-1]),
               where="post", color="grey", lw=0.8)
    a.step(e, np.append(np.nanmean(radial, 0), np.nanmean(radial, 0)[-1]),
           where="post", color="C0", label="mean")
    a.set_xlabel("r / R(z), above the outlet tube")
    a.set_ylabel("settled fines fraction / bed's")
    a.legend()
    a = ax[1, 1]
    for r in reps:
        e = 1e3*r["bed"]["axialEdges"]
        a.step(np.append(r["bed"]["axial"], r["bed"]["axial"][-1]), e,
               where="post", color="grey", lw=0.8)
    a.step(np.append(np.nanmean(axial, 0), np.nanmean(axial, 0)[-1]), e,
           where="post", color="C0", label="mean")
    a.set_xlabel("settled fines fraction / bed's")
    a.set_ylabel("z [mm]")
    a.legend()
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(out, "seedHopper_%s.png" % config)
    fig.savefig(png, dpi=110)
    plt.close(fig)
    lines.append("  plot: " + png)
    return ok


def replicate(name):
    """(config, k) of a run's name <config>_<k>, or None."""
    config, _, k = name.rpartition("_")
    return (config, int(k)) if config and k.isdigit() else None


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--record":
        writeRecord(runRecord(sys.argv[2]), sys.argv[3])
        print("seedHopper.py: record of %s in %s" % (sys.argv[2], sys.argv[3]))
        return
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    # Means over empty rings or slabs (a bed that does not reach them)
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    out = sys.argv[1]
    records = sys.argv[2] if len(sys.argv) == 3 else None
    configs = {}
    lines = ["seedHopper.py: %s" % os.path.abspath(out)]
    for info in sorted(glob.glob(os.path.join(out, "*_*", "seedHopper.info"))):
        run = os.path.dirname(info)
        key = replicate(os.path.basename(run))
        if key is None:
            continue
        if os.path.isfile(os.path.join(run, "seedHopper.done")):
            configs.setdefault(key[0], {})[key[1]] = runRecord(run)
        else:
            ckpts = glob.glob(os.path.join(run, "checkpoints", "demState_*.h5"))
            t = max([float(f.rsplit("_", 1)[1][:-3]) for f in ckpts],
                    default=0)
            lines.append("%s: not finished (latest checkpoint %g s of %g s)"
                         % (os.path.basename(run), t, readInfo(run)["endTime"]))
    kept = []
    for f in sorted(glob.glob(os.path.join(records, "*_*.json"))) \
            if records else []:
        key = replicate(os.path.basename(f)[:-len(".json")])
        if key is not None and key[1] not in configs.get(key[0], {}):
            configs.setdefault(key[0], {})[key[1]] = readRecord(f)
            kept.append(os.path.basename(f)[:-len(".json")])
    if kept:
        lines.append("from the records in %s (runs not in %s): %s"
                     % (os.path.abspath(records), os.path.abspath(out),
                        " ".join(kept)))
    ok = True
    for config in sorted(configs):
        reps = [configs[config][k] for k in sorted(configs[config])]
        ok = gatherConfig(config, reps, out, lines) and ok
    if not configs:
        lines.append("no finished run")
    summary = os.path.join(out, "seedHopper_summary.txt")
    with open(summary, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("seedHopper.py: summary %s; %s" % (
        summary, "no finished run" if not configs
        else "criteria met" if ok else "criteria FAILED"))
    sys.exit(2 if not configs else 0 if ok else 1)


if __name__ == "__main__":
    main()
