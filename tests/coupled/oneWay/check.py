#!/usr/bin/env python3
"""One-way check: the particles feel the gas (each reaches the terminal
velocity of Schiller-Naumann drag + pressure-gradient force = weight, 1 %,
as in ../settling), and the gas does not feel the particles: U and p equal
those of the particle-free run (prerun/, the same case without particles)
exactly, the gas is at rest and hydrostatic to the solver tolerance
(|U| < 1e-6 m/s, p + |g| z uniform to 1e-7 m^2/s^2), alpha = 1 and
Ksl = Fp = 0 exactly, and the log has no momentum exchange. (Two-way, the
same particles drive the gas at about 1e-3 m/s.) Exit 1 on failure."""
import math
import sys
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else ".")
from foamFields import latestTime, readField, readInternalField

case = sys.argv[1]
t = latestTime(case)
U = readField(f"{case}/{t}/lagrangian/demCloud/U")
d = readField(f"{case}/{t}/lagrangian/demCloud/d")
rhoP, rhoG, nu, g = 2500.0, 1.2, 1.5e-5, 9.81
mu = rhoG*nu
ok = True
for Ui, di in zip(U, d):
    W = (rhoP - rhoG)*math.pi*di**3/6*g
    v = W/(3*math.pi*mu*di)
    for _ in range(200):
        Re = rhoG*v*di/mu
        v = W/(3*math.pi*mu*di*(1 + 0.15*Re**0.687))
    err = abs(-Ui[2] - v)/v
    print(f"oneWay: d {di:.3e} m, w {-Ui[2]:.6f} m/s, terminal {v:.6f} m/s, "
          f"error {100*err:.3f} %")
    ok = ok and err < 0.01
# The mesh of system/blockMeshDict: 8 x 8 x 16 cells, dz 2.5 mm, x fastest
Ug = readInternalField(f"{case}/{t}/U")
p = readInternalField(f"{case}/{t}/p")
zc = [((i//64) + 0.5)*2.5e-3 for i in range(len(p))]
head = [pi + g*z for pi, z in zip(p, zc)]
uMax = max(math.sqrt(sum(c*c for c in u)) for u in Ug)
pSpread = max(head) - min(head)
alpha = readInternalField(f"{case}/{t}/alpha")
Ksl = readInternalField(f"{case}/{t}/Ksl")
Fp = readInternalField(f"{case}/{t}/Fp")
untouched = all(a == 1 for a in alpha) and all(k == 0 for k in Ksl) \
    and all(c == 0 for f in Fp for c in f)
same = readInternalField(f"{case}/prerun/{t}/U") == Ug \
    and readInternalField(f"{case}/prerun/{t}/p") == p
with open(f"{case}/log.dpmHopperFoam") as f:
    nExchange = sum("momentum exchange" in line for line in f)
print(f"oneWay: gas |U| max {uMax:.2e} m/s, spread of p + g z {pSpread:.2e} "
      f"m^2/s^2 over {len(p)} cells, alpha 1 and Ksl, Fp 0: {untouched}, "
      f"momentum exchange lines: {nExchange}; U, p equal to the "
      f"particle-free run's: {same}")
ok = ok and len(p) == 1024 and uMax < 1e-6 and pSpread < 1e-7 \
    and untouched and nExchange == 0 and same
print("oneWay:", "PASSED" if ok else "FAILED")
sys.exit(0 if ok else 1)
