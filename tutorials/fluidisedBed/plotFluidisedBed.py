#!/usr/bin/python3
"""fluidisedBed: the pressure drop of the bed against the superficial
velocity of the inlet ramp, beside the buoyant bed weight over the column
area and Wen & Yu's minimum fluidisation velocity; then, while bubbling
at 2 Umf, the pressure drop, the bed height and the segregation index over
time. A figure (fluidisedBed.png) and a summary (fluidisedBed_summary.txt).

- pressure drop: the probes below (plenum) and above the bed
  (system/controlDict), dp = rho (p0 - p1 - |g| (z1 - z0)) with the
  kinematic p (the gas's hydrostatic part removed);
- superficial velocity U0(t): the inlet table of 0/U;
- plateau: the time-weighted mean of dp while the inlet velocity is held,
  from 0.1 s after the ramp (the bed's start-up), against the buoyant
  weight over the area, sum(m) |g| (1 - rho/rho_p)/A;
- packed bed: least squares dp = a U0 + b U0^2 (Ergun's form) for
  U0 <= 0.6 Umf(Wen-Yu); the measured Umf is where it meets the plateau;
- Wen & Yu (1966): Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 with the
  Sauter mean diameter of the beads, sum d^3 / sum d^2;
- bed height, mean heights (postProcessing/bed, the bed monitor: the
  height below which 95 % of the mass lies, the phases' centres of mass,
  above the floor); segregation index S = mean height of the fines over
  that of the coarse beads (1: mixed, above 1: the fines float).
The beads' diameters, masses and phases are those of the latest frame of
the VTK series (VTK/demCloud.pvd).

usage: plotFluidisedBed.py caseDir [--check]   (--check: exit 1 unless the
plateau is within 5 % of the buoyant weight over the area and the measured
Umf within 10 % of Wen-Yu's)
"""
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

rhoG, nu, g = 1.2, 1.5e-5, 9.81            # constant/transportProperties, g
mu = rhoG*nu
area = 0.04*0.008                          # system/blockMeshDict
z0, z1 = 0.002, 0.154                      # probes, system/controlDict
tStartUp = 0.1                             # after the ramp, excluded


def inletTable(case):
    text = open(os.path.join(case, "0", "U")).read()
    rows = re.findall(r"\(\s*([0-9.e+-]+)\s*\(\s*\S+\s+\S+\s+([0-9.e+-]+)\s*\)\s*\)",
                      text[text.index("table"):])
    return [(float(t), float(u)) for t, u in rows]


def at(table, t):
    for (ta, ua), (tb, ub) in zip(table, table[1:]):
        if ta <= t <= tb:
            return ua + (ub - ua)*(t - ta)/(tb - ta)
    return table[-1][1]


def beads(case):
    """Diameters, masses, phases of the latest frame of VTK/demCloud.pvd"""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    pvd = os.path.join(case, "VTK", "demCloud.pvd")
    frames = ET.parse(pvd).getroot().iter("DataSet")
    last = max(frames, key=lambda e: float(e.get("timestep")))
    f = last.get("file")
    # A parallel run writes one .pvtp (a piece per processor) per frame
    reader = (vtk.vtkXMLPPolyDataReader() if f.endswith(".pvtp")
              else vtk.vtkXMLPolyDataReader())
    reader.SetFileName(os.path.join(case, "VTK", f))
    reader.Update()
    pd = reader.GetOutput().GetPointData()
    return [vtk_to_numpy(pd.GetArray(n)) for n in ("d", "mass", "phase")]


def wenYu(d, rhoP):
    Ar = rhoG*(rhoP - rhoG)*g*d**3/mu**2
    return (math.sqrt(33.7**2 + 0.0408*Ar) - 33.7)*mu/(rhoG*d)


def timeMean(ts, ys):
    """Trapezoidal mean of y over t (mean of the values for one sample)"""
    if len(ts) < 2:
        return sum(ys)/len(ys)
    s = sum(0.5*(ya + yb)*(tb - ta)
            for ta, tb, ya, yb in zip(ts, ts[1:], ys, ys[1:]))
    return s/(ts[-1] - ts[0])


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    check = "--check" in sys.argv
    table = inletTable(case)
    tRamp, URamp = next((t, u) for t, u in table if u == max(v for _, v in table))
    d, m, phase = beads(case)
    rhoP = float(sum(m)/sum(math.pi*d**3/6))
    weight = float(sum(m))*g*(1 - rhoG/rhoP)/area
    d32 = float(sum(d**3)/sum(d**2))
    UmfWY = wenYu(d32, rhoP)

    samples = []
    with open(os.path.join(case, "postProcessing", "pressure", "0", "p")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            t, p0, p1 = (float(x) for x in line.split()[:3])
            samples.append((t, at(table, t), rhoG*(p0 - p1 - g*(z1 - z0))))
    bed, columns = [], []
    with open(os.path.join(case, "postProcessing", "bed", "0", "bed.dat")) as f:
        for line in f:
            if line.startswith("# time"):
                columns = line[1:].split()
            elif not line.startswith("#") and line.strip():
                bed.append([float(x) for x in line.split()])
    # Columns: time, height, mean, then fines' and coarse's mean heights
    bed = [[r[0], r[1], r[2], r[columns.index("mean_fines")],
            r[columns.index("mean_coarse")]] for r in bed]

    hold = [(t, dp) for t, U, dp in samples if t >= tRamp + tStartUp]
    packed = [(U, dp) for t, U, dp in samples if 0 < U <= 0.6*UmfWY]
    lines = [f"beads: {len(d)}, Sauter mean diameter {1e3*d32:.3f} mm, "
             f"density {rhoP:.0f} kg/m^3; buoyant weight over area "
             f"{weight:.1f} Pa",
             f"Wen-Yu: Umf {UmfWY:.3f} m/s (Sauter mean); the inlet ramps to "
             f"{URamp} m/s ({URamp/UmfWY:.2f} Umf) in {tRamp} s"]
    ok = True
    a = b = Umf = plateau = None
    if len(packed) > 10:
        s11 = sum(U**2 for U, _ in packed)
        s12 = sum(U**3 for U, _ in packed)
        s22 = sum(U**4 for U, _ in packed)
        r1 = sum(U*dp for U, dp in packed)
        r2 = sum(U**2*dp for U, dp in packed)
        det = s11*s22 - s12**2
        a, b = (r1*s22 - r2*s12)/det, (s11*r2 - s12*r1)/det
        lines.append(f"packed bed: dp = {a:.1f} U0 + {b:.1f} U0^2 [Pa] "
                     f"({len(packed)} samples, U0 <= {0.6*UmfWY:.3f} m/s)")
    if len(hold) > 10:
        ht, hp = [t for t, _ in hold], [dp for _, dp in hold]
        plateau = timeMean(ht, hp)
        rms = math.sqrt(timeMean(ht, [(p - plateau)**2 for p in hp]))
        lines.append(f"plateau (held {URamp} m/s, from {tRamp + tStartUp:.2f} "
                     f"s): {plateau:.1f} Pa, {100*(plateau/weight - 1):+.2f} % "
                     f"of the buoyant weight over area; fluctuation rms "
                     f"{rms:.1f} Pa ({100*rms/plateau:.1f} %)")
        ok = ok and abs(plateau/weight - 1) < 0.05
        if a is not None:
            Umf = ((-a + math.sqrt(a*a + 4*b*plateau))/(2*b) if b > 0
                   else plateau/a)
            lines.append(f"Umf: measured {Umf:.3f} m/s, Wen-Yu {UmfWY:.3f} "
                         f"m/s: {100*(Umf/UmfWY - 1):+.2f} %")
            ok = ok and abs(Umf/UmfWY - 1) < 0.10
        bh = [r for r in bed if r[0] >= tRamp + tStartUp]
        if len(bh) > 1:
            bt = [r[0] for r in bh]
            H = timeMean(bt, [r[1] for r in bh])
            Hrms = math.sqrt(timeMean(bt, [(r[1] - H)**2 for r in bh]))
            S = [r[3]/r[4] for r in bh]
            lines.append(f"bubbling: bed height {1e3*H:.1f} mm (rms "
                         f"{1e3*Hrms:.1f} mm; packed {1e3*bed[0][1]:.1f} mm); "
                         f"segregation index {timeMean(bt, S):.3f} (from "
                         f"{bed[0][3]/bed[0][4]:.3f} packed, {S[-1]:.3f} at "
                         f"{bt[-1]:.2f} s)")
    else:
        ok = False
        lines.append("no samples of the held velocity (a cut-short run)")
    with open(os.path.join(case, "fluidisedBed_summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    ramp = [(U, dp) for t, U, dp in samples if t <= tRamp]
    held = [(U, dp) for t, U, dp in samples if t > tRamp]
    axp = ax[0][0]
    axp.plot([U for U, _ in ramp], [dp for _, dp in ramp], ".", ms=2,
             color="C0", label="ramp")
    if held:
        axp.plot([U for U, _ in held], [dp for _, dp in held], ".", ms=2,
                 color="C1", label=f"held at {URamp} m/s (bubbling)")
    axp.axhline(weight, color="k", lw=1, label="buoyant weight / area")
    if a is not None:
        us = [0.01*i*max(Umf or 0, UmfWY) for i in range(101)]
        axp.plot(us, [a*u + b*u*u for u in us], "--", color="C2",
                 label="packed-bed fit (Ergun's form)")
    axp.axvline(UmfWY, color="C3", ls=":", label=f"Umf Wen-Yu {UmfWY:.3f} m/s")
    if Umf is not None:
        axp.axvline(Umf, color="C2", ls="-.", label=f"Umf measured {Umf:.3f} m/s")
    axp.set_xlabel("superficial velocity U0 [m/s]")
    axp.set_ylabel("bed pressure drop [Pa]")
    axp.set_ylim(0, 1.6*weight)
    axp.legend(fontsize=8, loc="lower right")
    axp.set_title("Fluidisation curve")
    axt = ax[0][1]
    axt.plot([t for t, _, _ in samples], [dp for _, _, dp in samples], lw=0.6)
    axt.axhline(weight, color="k", lw=1, label="buoyant weight / area")
    axt.axvline(tRamp, color="grey", ls=":", label="end of the ramp")
    axt.set_xlabel("time [s]")
    axt.set_ylabel("bed pressure drop [Pa]")
    axt.set_ylim(0, 1.6*weight)
    axt.legend(fontsize=8)
    axt.set_title("Pressure drop")
    axh = ax[1][0]
    bt = [r[0] for r in bed]
    axh.plot(bt, [1e3*r[1] for r in bed], label="bed height (95 % of mass)")
    axh.plot(bt, [1e3*r[3] for r in bed], label="mean height, fines")
    axh.plot(bt, [1e3*r[4] for r in bed], label="mean height, coarse")
    axh.axvline(tRamp, color="grey", ls=":")
    axh.set_xlabel("time [s]")
    axh.set_ylabel("height above the distributor [mm]")
    axh.legend(fontsize=8)
    axh.set_title("Bed height")
    axs = ax[1][1]
    axs.plot(bt, [r[3]/r[4] for r in bed], color="C4")
    axs.axhline(1, color="k", lw=0.5)
    axs.axvline(tRamp, color="grey", ls=":")
    axs.set_xlabel("time [s]")
    axs.set_ylabel("mean height fines / coarse")
    axs.set_title("Segregation index")
    for x in ax.flat:
        x.grid(alpha=0.3)
    fig.suptitle(f"Bidisperse bed of glass beads in air: {len(d)} beads, "
                 f"d32 {1e3*d32:.2f} mm", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "fluidisedBed.png"), dpi=110)
    print("plotFluidisedBed.py: fluidisedBed.png, fluidisedBed_summary.txt")
    if check and not ok:
        print("plotFluidisedBed.py: FAILED (plateau within 5 % of the buoyant "
              "weight over area, Umf within 10 % of Wen-Yu)")
        sys.exit(1)


if __name__ == "__main__":
    main()
