#!/usr/bin/env python3
"""Settling check: every particle's velocity equals the terminal velocity
of the drag law's force balance (Schiller-Naumann, formulation A: drag +
pressure-gradient force = weight), within 1 %; the momentum the particles
gained equals what the gas lost at every fluid step (printed to 12
digits: 1e-9 relative); the log names the drag update of the case's
dragUpdate (fluidStep, the default, or demStep: settlingDemStep).
Exit 1 on failure."""
import math
import re
import sys
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else ".")
from foamFields import latestTime, readField, momentumImbalance

case = sys.argv[1]
t = latestTime(case)
U = readField(f"{case}/{t}/lagrangian/demCloud/U")
d = readField(f"{case}/{t}/lagrangian/demCloud/d")
rhoP, rhoG, nu, g = 2500.0, 1.2, 1.5e-5, 9.81
mu = rhoG*nu
ok = True
for Ui, di in zip(U, d):
    Vp = math.pi*di**3/6
    W = (rhoP - rhoG)*Vp*g
    v = W/(3*math.pi*mu*di)
    for _ in range(200):
        Re = rhoG*v*di/mu
        v = W/(3*math.pi*mu*di*(1 + 0.15*Re**0.687))
    err = abs(-Ui[2] - v)/v
    print(f"settling: d {di:.3e} m, w {-Ui[2]:.6f} m/s, terminal {v:.6f} m/s, "
          f"Re {rhoG*v*di/mu:.3f}, error {100*err:.3f} %")
    ok = ok and err < 0.01 and abs(Ui[0]) < 1e-2*v and abs(Ui[1]) < 1e-2*v
imbalance, nSteps = momentumImbalance(f"{case}/log.dpmHopperFoam")
print(f"settling: momentum gained by the particles against lost by the gas "
      f"over {nSteps} fluid steps: largest relative difference {imbalance:.2e}")
ok = ok and nSteps > 100 and imbalance < 1e-9
with open(f"{case}/constant/demProperties") as f:
    demStep = re.search(r"dragUpdate\s+demStep", f.read()) is not None
with open(f"{case}/log.dpmHopperFoam") as f:
    mode = re.search(r"coefficient per (\w+) step", f.read())
expected = "DEM" if demStep else "fluid"
print(f"settling: drag coefficient per {mode.group(1) if mode else '?'} step "
      f"(expected {expected})")
ok = ok and mode is not None and mode.group(1) == expected
print("settling:", "PASSED" if ok else "FAILED")
sys.exit(0 if ok else 1)
