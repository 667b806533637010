#!/usr/bin/env python3
"""Fluidisation check: the bed pressure drop (probes below and above the
bed, kinematic p times rho, the gas's hydrostatic part removed) against
the superficial velocity of the inlet ramp. The plateau (the mean over
the hold at the ramp's end velocity, 1.7 Umf of Wen-Yu, from 0.08 s after
the ramp: after the start-up transient of the bed breaking loose, over
several bubble or slug cycles) equals the bed's buoyant weight over the column area within 5 %; the packed-bed branch (U0 <= 0.6 Umf of Wen-Yu) is fitted
with dp = a U0 + b U0^2 (Ergun's form), and its intersection with the
plateau, the measured minimum fluidisation velocity, is within 10 % of
Wen & Yu's Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7. The gas's momentum
balance: the pressure drop times the area equals the force the gas
exchanged with the particles less their gas-weight buoyancy (formulation B:
the particles' gas force is the drag plus rho V_p |g|; the log's "gas
lost" per fluid step), on average over the packed branch and over the
hold, within 1 %; and the exchange balances at every step (round-off).
Exit 1 on failure."""
import bisect
import math
import re
import sys
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else ".")
from foamFields import latestTime, momentumImbalance, readField

case = sys.argv[1]
rhoG, nu, g, d, rhoP = 1.2, 1.5e-5, 9.81, 1e-3, 2500.0
mu = rhoG*nu
area = 0.012*0.012
z0, z1 = 0.0015, 0.0885                      # probe heights, controlDict
# The inlet of 0/U: (0 (0 0 0)) (tRamp (0 0 URamp)) (tEnd (0 0 URamp))
with open(f"{case}/0/U") as f:
    ramp = re.search(r"table\s*\(\s*\(0 \(0 0 0\)\)\s*\(([0-9.e-]+) \(0 0 "
                     r"([0-9.e-]+)\)\)", f.read())
tRamp, URamp = float(ramp.group(1)), float(ramp.group(2))
tHold = tRamp + 0.08

samples = []
with open(f"{case}/postProcessing/pressure/0/p") as f:
    for line in f:
        if line.startswith("#") or not line.strip():
            continue
        t, p0, p1 = (float(x) for x in line.split()[:3])
        samples.append((t, URamp*min(t/tRamp, 1),
                        rhoG*(p0 - p1 - g*(z1 - z0))))

dEach = readField(f"{case}/{latestTime(case)}/lagrangian/demCloud/d")
n = len(dEach)
solidVolume = sum(math.pi*di**3/6 for di in dEach)

# The gas force on the particles [N] of the gas state at time t: the
# exchange ("gas lost" [N s], over the fluid step) of the step that starts
# at t (printed after the "Time = t" line), whose drag is that of the gas
# velocity of t frozen over the step. (The step ending at t lags the gas
# of t by a step, 1-3 % of the drag while the inlet ramps.)
# The exchange printed after "Time = t, N DEM steps" is that of the N DEM
# steps of dt that led to t (the fluid step is Courant-limited, controlDict
# adjustTimeStep): the force on the gas of t is it over N dt
logSteps = []
with open(f"{case}/log.dpmHopperFoam") as f:
    t = N = None
    for line in f:
        m = re.match(r"^Time = ([0-9.e-]+), ([0-9]+) DEM steps", line)
        if m:
            t, N = float(m.group(1)), int(m.group(2))
        m = re.match(r"^DEM t = \S+ s, dt ([0-9.e-]+) s", line)
        if m and N is not None:
            step = N*float(m.group(1))
        m = re.search(r"gas lost \(\S+ \S+ ([^ )]+)\)", line)
        if m and t is not None:
            logSteps.append((t, float(m.group(1))/step))
            t = N = None
# Probe times are written in full, log times with timePrecision digits
probeTimes = [t for t, _, _ in samples]
lost = {}
for t, F in logSteps:
    k = bisect.bisect_left(probeTimes, t - 1e-5)
    if k < len(probeTimes) and abs(probeTimes[k] - t) < 1e-5:
        lost[probeTimes[k]] = F
weight = n*rhoP*math.pi*d**3/6*g*(1 - rhoG/rhoP)/area
Ar = rhoG*(rhoP - rhoG)*g*d**3/mu**2
UmfWY = (math.sqrt(33.7**2 + 0.0408*Ar) - 33.7)*mu/(rhoG*d)

# The hold's mean in time (each probe sample weighs its fluid step)
hold = [(t1 - t0, dp) for (t0, _, _), (t1, _, dp) in zip(samples, samples[1:])
        if t1 >= tHold]
plateauSamples = [dp for _, dp in hold]
plateau = sum(w*dp for w, dp in hold)/sum(w for w, _ in hold)
packed = [(U, dp) for t, U, dp in samples if 0 < U <= 0.6*UmfWY]
# Least squares dp = a U + b U^2
s11 = sum(U**2 for U, _ in packed)
s12 = sum(U**3 for U, _ in packed)
s22 = sum(U**4 for U, _ in packed)
r1 = sum(U*dp for U, dp in packed)
r2 = sum(U**2*dp for U, dp in packed)
det = s11*s22 - s12**2
a, b = (r1*s22 - r2*s12)/det, (s11*r2 - s12*r1)/det
Umf = (-a + math.sqrt(a*a + 4*b*plateau))/(2*b) if b > 0 else plateau/a
def forceRatio(select):
    """Mean pressure drop x area over mean exchanged force less buoyancy"""
    pairs = [(dp*area, lost[t] - rhoG*g*solidVolume)
             for t, U, dp in samples if select(t, U) and t in lost]
    return (sum(p for p, _ in pairs)/sum(F for _, F in pairs), len(pairs))


ratioPacked, nPacked = forceRatio(lambda t, U: 0 < U <= 0.6*UmfWY)
ratioHold, nHold = forceRatio(lambda t, U: t >= tHold)
imbalance, nSteps = momentumImbalance(f"{case}/log.dpmHopperFoam")
errW = plateau/weight - 1
errU = Umf/UmfWY - 1
spread = max(plateauSamples) - min(plateauSamples)
print(f"fluidisation: {len(samples)} samples, ramp {URamp/tRamp:.3g} m/s^2 "
      f"to {URamp} m/s ({URamp/UmfWY:.2f} Umf of Wen-Yu); "
      f"packed bed dp = {a:.1f} U + {b:.1f} U^2 [Pa, m/s] from {len(packed)}")
print(f"fluidisation: plateau {plateau:.1f} Pa over {len(plateauSamples)} "
      f"samples from {tHold:.3g} s (range {spread:.1f} Pa), buoyant weight over area "
      f"{weight:.1f} Pa ({n} particles): error {100*errW:+.2f} %")
print(f"fluidisation: Umf measured {Umf:.4f} m/s, Wen-Yu {UmfWY:.4f} m/s "
      f"(Ar {Ar:.0f}): error {100*errU:+.2f} %")
print(f"fluidisation: pressure drop x area over exchanged force: packed "
      f"bed {ratioPacked:.4f} ({nPacked} steps), hold {ratioHold:.4f} "
      f"({nHold} steps); exchange imbalance {imbalance:.2e} over {nSteps} "
      f"steps")
ok = len(plateauSamples) > 20 and len(packed) > 20 and abs(errW) < 0.05 \
    and abs(errU) < 0.10 and nPacked > 20 and nHold > 20 \
    and abs(ratioPacked - 1) < 0.01 and abs(ratioHold - 1) < 0.01 \
    and nSteps > 0 and imbalance < 1e-9
print("fluidisation:", "PASSED" if ok else "FAILED")
sys.exit(0 if ok else 1)
