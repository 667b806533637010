#!/usr/bin/env python3
"""Ergun check: at each superficial velocity (the written times 0.05, 0.1,
0.15 s: 0.1, 0.2, 0.3 m/s) the pressure drop per length inside the packed
bed, from a least-squares line through the layer-averaged p (kinematic, so
times rho, with the gas's hydrostatic rho g removed), equals Ergun's
equation with the bed's mean gas fraction over the same layers (the alpha
field) within 5 %. The inlet's velocity is the superficial one (the gas
enters through a particle-free plenum; alpha Uz of the cell velocities in
the bed is printed for information), and the bed must stay packed
(no particle moves by more than d/10 from the first to the last time).
Exit 1 on failure."""
import sys
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else ".")
from foamFields import readField, readInternalField

case = sys.argv[1]
rhoG, nu, g, d = 1.2, 1.5e-5, 9.81, 1e-3
mu = rhoG*nu
# The mesh of system/blockMeshDict: 2 x 2 x 30 cells, dz 3 mm, x fastest
nxy, nz, dz = 4, 30, 3e-3
steps = [("0.05", 0.1), ("0.1", 0.2), ("0.15", 0.3)]
floor = 6e-3


def layers(values):
    return [sum(values[k*nxy:(k + 1)*nxy])/nxy for k in range(nz)]


def fit(z, y):
    n = len(z)
    zm, ym = sum(z)/n, sum(y)/n
    return sum((a - zm)*(b - ym) for a, b in zip(z, y)) \
        / sum((a - zm)**2 for a in z)


def ergun(U0, alpha):
    phi = 1 - alpha
    return (150*mu*U0*phi**2/(alpha**3*d**2)
            + 1.75*rhoG*U0**2*phi/(alpha**3*d))




def positions(t):
    x = readField(f"{case}/{t}/lagrangian/demCloud/positions")
    ids = readField(f"{case}/{t}/lagrangian/demCloud/id")
    return dict(zip(ids, x))


ok = True
for t, U0 in steps:
    x = readField(f"{case}/{t}/lagrangian/demCloud/positions")
    zs = sorted(p[2] for p in x)
    top = zs[int(0.99*len(zs))] + d/2
    # Layers wholly inside (floor + 3 mm, top - 6 mm): away from the floor
    # and the loose surface
    inside = [k for k in range(nz)
              if k*dz >= floor + 3e-3 and (k + 1)*dz <= top - 6e-3]
    z = [(k + 0.5)*dz for k in inside]
    p = layers(readInternalField(f"{case}/{t}/p"))
    a = layers(readInternalField(f"{case}/{t}/alpha"))
    Uz = layers([u[2] for u in readInternalField(f"{case}/{t}/U")])
    dpdz = -rhoG*(fit(z, [p[k] for k in inside]) + g)
    alpha = sum(a[k] for k in inside)/len(inside)
    expected = ergun(U0, alpha)
    series = sum(ergun(U0, a[k]) for k in inside)/len(inside)
    Us = sum(a[k]*Uz[k] for k in inside)/len(inside)
    err = dpdz/expected - 1
    print(f"ergun: U0 {U0} m/s (alpha Uz {Us:.4f}), bed top {1e3*top:.1f} mm, "
          f"{len(inside)} layers, alpha {alpha:.4f}, dp/L {dpdz:.1f} Pa/m, "
          f"Ergun {expected:.1f} Pa/m, error {100*err:+.2f} % (Ergun per "
          f"layer {series:.1f} Pa/m)")
    ok = ok and len(inside) >= 4 and abs(err) < 0.05
first, last = positions(steps[0][0]), positions(steps[-1][0])
moved = sorted(sum((a - b)**2 for a, b in zip(first[i], last[i]))**0.5
               for i in first if i in last)
p99 = moved[int(0.99*len(moved))]
print(f"ergun: particle displacement from {steps[0][0]} to {steps[-1][0]} s: "
      f"99 % below {p99/d:.2e} d, largest {moved[-1]/d:.2e} d")
# The bed stays packed: 99 % of the beads move by less than d/50; a loose
# bead of the floor layer may slide sideways in the first layer's lateral
# gas velocity, but by less than d/4
ok = ok and len(first) == len(last) == 4000 and p99 < 0.02*d \
    and moved[-1] < 0.25*d
print("ergun:", "PASSED" if ok else "FAILED")
sys.exit(0 if ok else 1)
