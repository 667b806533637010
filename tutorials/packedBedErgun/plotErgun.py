#!/usr/bin/python3
"""packedBedErgun: pressure drop per length of the bed against the
superficial velocity, beside Ergun's equation with the bed's void fraction
(the alpha field), from every written time; a plot (ergun.png) and a table
of the deviation (ergun_table.txt).

The pressure drop: a least-squares line through the layer-averaged
kinematic pressure over the layers wholly inside the bed (3 mm above the
floor to 6 mm below the bed top), dp/L = -rho (dp/dz + |g|); alpha: the
mean of the same layers; U0: the inlet's value at the written time (0/U).

usage: plotErgun.py caseDir [--check]   (--check: exit 1 if a deviation
exceeds 5 %)
"""
import os
import re
import sys

rhoG, nu, g, d = 1.2, 1.5e-5, 9.81, 1e-3
mu = rhoG*nu
nxy, nz, dz, floor = 4, 30, 3e-3, 6e-3     # system/blockMeshDict, the floor


def values(path):
    """Internal field (list) of an ASCII volField, or a uniform value."""
    text = open(path).read()
    rest = text[text.index("internalField"):]
    if rest.split()[1] == "uniform":
        v = rest[len("internalField"):rest.index(";")].replace("uniform", "")
        return [tuple(float(x) for x in v.strip().strip("()").split())]
    body = rest[rest.index("(") + 1:rest.index("boundaryField")]
    body = body[:body.rindex(")")]
    if "(" in body:
        return [tuple(float(x) for x in t.split())
                for t in re.findall(r"\(([^()]*)\)", body)]
    return [float(x) for x in body.split()]


def cloudZ(path):
    text = open(path).read()
    return [float(m.split()[2]) for m in
            re.findall(r"\(([^()]*)\)\s*-?\d+", text[text.index("}") + 1:])]


def inletTable(case):
    text = open(os.path.join(case, "0", "U")).read()
    rows = re.findall(r"\(\s*([0-9.e+-]+)\s*\(\s*\S+\s+\S+\s+([0-9.e+-]+)\s*\)\s*\)",
                      text[text.index("table"):])
    return [(float(t), float(u)) for t, u in rows]


def at(table, t):
    for (t0, u0), (t1, u1) in zip(table, table[1:]):
        if t0 <= t <= t1:
            return u0 + (u1 - u0)*(t - t0)/(t1 - t0)
    return table[-1][1]


def ergun(U0, alpha):
    phi = 1 - alpha
    return (150*mu*U0*phi**2/(alpha**3*d**2)
            + 1.75*rhoG*U0**2*phi/(alpha**3*d))


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    check = "--check" in sys.argv
    table = inletTable(case)
    times = sorted((float(n), n) for n in os.listdir(case)
                   if re.fullmatch(r"[0-9.e-]+", n) and float(n) > 0
                   and os.path.isfile(os.path.join(case, n, "p")))
    rows = []
    for t, name in times:
        U0 = at(table, t)
        z = sorted(cloudZ(os.path.join(case, name, "lagrangian", "demCloud",
                                       "positions")))
        top = z[int(0.99*len(z))] + d/2
        inside = [k for k in range(nz)
                  if k*dz >= floor + 3e-3 and (k + 1)*dz <= top - 6e-3]
        if len(inside) < 2 or U0 <= 0:
            continue
        p = values(os.path.join(case, name, "p"))
        a = values(os.path.join(case, name, "alpha"))
        pl = [sum(p[k*nxy:(k + 1)*nxy])/nxy for k in inside]
        al = [sum(a[k*nxy:(k + 1)*nxy])/nxy for k in inside]
        zc = [(k + 0.5)*dz for k in inside]
        zm, pm = sum(zc)/len(zc), sum(pl)/len(pl)
        slope = sum((x - zm)*(y - pm) for x, y in zip(zc, pl)) \
            / sum((x - zm)**2 for x in zc)
        alpha = sum(al)/len(al)
        rows.append((t, U0, alpha, -rhoG*(slope + g), ergun(U0, alpha)))
    if not rows:
        sys.exit("plotErgun.py: no written time with gas through the bed")
    with open(os.path.join(case, "ergun_table.txt"), "w") as f:
        f.write("# t [s]  U0 [m/s]  alpha  dp/L [Pa/m]  Ergun [Pa/m]  "
                "deviation [%]\n")
        for t, U0, alpha, dp, e in rows:
            f.write(f"{t:8.3f} {U0:8.3f} {alpha:7.4f} {dp:10.1f} {e:10.1f} "
                    f"{100*(dp/e - 1):+8.2f}\n")
    print(open(os.path.join(case, "ergun_table.txt")).read(), end="")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    alpha = sum(r[2] for r in rows)/len(rows)
    Umax = 1.1*max(r[1] for r in rows)
    us = [Umax*i/100 for i in range(101)]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(us, [ergun(u, alpha) for u in us], "k-",
            label=f"Ergun, alpha = {alpha:.3f}")
    ax.plot([r[1] for r in rows], [r[3] for r in rows], "o", color="C3",
            label="dpmFoam (Gidaspow drag)")
    ax.set_xlabel("superficial velocity U0 [m/s]")
    ax.set_ylabel("pressure drop per length [Pa/m]")
    ax.set_title("Packed bed of 1 mm glass beads in air")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "ergun.png"), dpi=120)
    worst = max(abs(r[3]/r[4] - 1) for r in rows)
    print(f"plotErgun.py: largest deviation {100*worst:.2f} % "
          f"({len(rows)} velocities); ergun.png, ergun_table.txt")
    if check and (worst > 0.05 or len(rows) < 5):
        print("plotErgun.py: FAILED (Ergun within 5 % at five or more velocities)")
        sys.exit(1)


if __name__ == "__main__":
    main()
