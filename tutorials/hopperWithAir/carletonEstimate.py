#!/usr/bin/python3
"""The literature's estimate of what the air does to this hopper's rate.

Carleton (1972) balances, at the orifice, the beads' acceleration against
gravity and the drag of air at rest on a bead moving at the orifice
velocity v0, with a drag coefficient going as Re^(-2/3) (the intermediate
regime; at bead Reynolds numbers below about 1 the estimate is flagged):

    4 v0^2 sin(theta)/D0 + 15 rho_f^(1/3) mu^(2/3) v0^(4/3)
                           / (rho_p d^(5/3) D0^(1/3)) = g

theta the cone's half angle, D0 the orifice diameter, d and rho_p the
beads', rho_f and mu the gas's. Without the second term it is the hopper's
granular orifice velocity; the rate goes as v0 at a given bulk density, so
the ratio of the two roots is the rate with air over the rate without.
Printed for the case's gas and for a gas of 10 times its viscosity (the
probe in README.md).

usage: carletonEstimate.py case [--D m] [--Hcone m] [--D0 m]
Reads rho and nu from <case>/constant/transportProperties and the first
phase's density and fixed diameter from <case>/constant/demProperties
(foamDictionary); writes <case>/carleton_summary.txt.
"""
import argparse
import math
import os
import subprocess
import sys


def entry(path, key):
    """A scalar entry of an OpenFOAM dictionary (its last word)"""
    out = subprocess.run(["foamDictionary", "-entry", key, "-value", path],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("carletonEstimate.py: no %s in %s" % (key, path))
    return float(out.stdout.split()[-1].rstrip(";"))


def orifice_velocity(g, theta, D0, drag):
    """The root v0 of 4 v0^2 sin(theta)/D0 + drag v0^(4/3) = g (bisection)"""
    lo, hi = 0.0, math.sqrt(g*D0/(4*math.sin(theta)))
    for _ in range(200):
        v = 0.5*(lo + hi)
        if 4*v*v*math.sin(theta)/D0 + drag*v**(4/3) > g:
            hi = v
        else:
            lo = v
    return 0.5*(lo + hi)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--D", type=float, default=0.06, help="cylinder [m]")
    ap.add_argument("--Hcone", type=float, default=0.05, help="cone [m]")
    ap.add_argument("--D0", type=float, default=0.005, help="orifice [m]")
    ap.add_argument("--g", type=float, default=9.81)
    a = ap.parse_args()
    tp = os.path.join(a.case, "constant", "transportProperties")
    dp = os.path.join(a.case, "constant", "demProperties")
    rhoF, nu = entry(tp, "rho"), entry(tp, "nu")
    phase = subprocess.run(["foamDictionary", "-entry", "phases", "-keywords",
                            dp], capture_output=True, text=True).stdout.split()
    if not phase:
        sys.exit("carletonEstimate.py: no phases in " + dp)
    rhoP = entry(dp, "phases/%s/density" % phase[0])
    d = entry(dp, "phases/%s/sizeDistribution/diameter" % phase[0])
    theta = math.atan(0.5*(a.D - a.D0)/a.Hcone)
    v00 = orifice_velocity(a.g, theta, a.D0, 0.0)
    lines = ["Carleton (1972) at the orifice: D0 %g m, half angle %.2f deg, "
             "beads %g m of %g kg/m3; granular v0 %.4f m/s"
             % (a.D0, math.degrees(theta), d, rhoP, v00)]
    for name, mu in (("gas", rhoF*nu), ("gas, 10x viscosity", 10*rhoF*nu)):
        drag = 15*rhoF**(1/3)*mu**(2/3)/(rhoP*d**(5/3)*a.D0**(1/3))
        v0 = orifice_velocity(a.g, theta, a.D0, drag)
        re = rhoF*v0*d/mu
        lines.append("  %s (mu %.3g Pa s): v0 %.4f m/s, bead Re %.2f%s, "
                     "rate ratio %.4f" % (name, mu, v0, re,
                                          " (below the regime)" if re < 1
                                          else "", v0/v00))
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    with open(os.path.join(a.case, "carleton_summary.txt"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
