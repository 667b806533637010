/*---------------------------------------------------------------------------*\
Application
    demBench

Description
    Timed benchmark of the DEM engine (not a pass/fail test). Builds a
    settled, dense bed in a box with flat walls (or in the triangulated
    hopper), then times a fixed number of steps and prints particle-steps
    per second and the memory per particle.

    Physics (comparable with other codes): linear spring-dashpot with
    tangential history, kn = 250 N/m, kt = 2/7 kn, e = 0.5, friction 0.5,
    density 2500 kg/m^3, gravity, time step 1/20 of the collision time of
    the smallest pair, Verlet skin 0.3 of the mean diameter.

    Beds:
      mono    d = 0.68 mm, particles on a simple-cubic lattice at contact
              (about six contacts each), relaxed under gravity until at rest
      poly10  d uniform by number in [0.2, 2.0] mm, placed at random
              (solids fraction 0.4, largest first) and compacted by
              gravity until at rest
      hopper  the mono bed inside the 6 cm hopper STL of hopperMonodisperse
              (triangulated walls), poured and settled

Usage
    demBench [-bed mono|poly10|hopper] [-n N] [-steps S]
\*---------------------------------------------------------------------------*/
#include "argList.H"
#include "demCloud.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "clockTime.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"
#include <ctime>
#include <fstream>
#include <random>
#include <unistd.h>

using namespace Foam;

namespace
{

//- Resident memory of this process [bytes]
double rssBytes()
{
    std::ifstream f("/proc/self/statm");
    double pages = 0, rss = 0;
    f >> pages >> rss;
    return rss*sysconf(_SC_PAGESIZE);
}

std::string physics(const scalar skin, const std::string& walls)
{
    OStringStream os;
    os  << "contactModel linearSpringDashpot;"
        << " collisionTimeRatio 20; skin " << skin << ";"
        << " phases { glass { density 2500; kn 250; restitution 0.5;"
        << " friction 0.5; } }"
        << " wallMaterials { steel { kn 250; restitution 0.5; friction 0.5; } }"
        << " walls { " << walls.c_str() << " }";
    return os.str();
}

std::string boxWalls(const scalar Lx, const scalar Ly)
{
    OStringStream os;
    os  << " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
        << " x1 { type plane; point (" << Lx << " 0 0); normal (-1 0 0); material steel; }"
        << " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
        << " y1 { type plane; point (0 " << Ly << " 0); normal (0 -1 0); material steel; }"
        << " z0 { type plane; point (0 0 0); normal (0 0 1); material steel; }";
    return os.str();
}

//- Settle until the kinetic energy per particle is below m g d / 1e4
void settle(dem::demCloud& cloud, const scalar dRef, const scalar maxTime)
{
    const dem::particleStore& p = cloud.particles();
    const scalar eRef = 1e-4*p.totalMass()/max(p.size(), 1)*9.81*dRef;
    label s = 0;
    while (cloud.time() < maxTime)
    {
        cloud.step();
        if (++s % 500 == 0 && cloud.kineticEnergy()/p.size() < eRef) break;
    }
    Info<< "demBench: settled at t = " << cloud.time() << " s ("
        << (cloud.time() >= maxTime ? "time limit" : "at rest") << ")"
        << ", max overlap/d " << cloud.maxOverlapRatio() << ", KE/N "
        << cloud.kineticEnergy()/p.size() << " J" << endl;
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("bed", "name", "mono (default), poly10 or hopper");
    argList::addOption("n", "N", "particles (1e5 mono, 5e4 poly10, 15540 hopper)");
    argList::addOption("steps", "S", "timed steps (1000)");
    argList::addOption("surface", "file", "hopper STL (hopper bed)");
    argList args(argc, argv, false, false, false);
    const word bed = args.getOrDefault<word>("bed", "mono");
    const label steps = args.getOrDefault<label>("steps", 1000);
    label n = args.getOrDefault<label>
    (
        "n", bed == "poly10" ? 50000 : (bed == "hopper" ? 15540 : 100000)
    );

    const double rss0 = rssBytes();
    std::mt19937_64 gen(1);
    std::uniform_real_distribution<double> u(0, 1);
    std::unique_ptr<dem::demCloud> cloud;

    if (bed == "mono")
    {
        const scalar d = 0.68e-3;
        const label nx = label(std::ceil(std::sqrt(n/20.0)));
        const scalar L = nx*d;
        IStringStream is(physics(0.3*d, boxWalls(L, L)));
        cloud.reset(new dem::demCloud(dictionary(is), vector(0, 0, -9.81)));
        for (label k = 0; cloud->particles().size() < n; ++k)
        for (label j = 0; j < nx && cloud->particles().size() < n; ++j)
        for (label i = 0; i < nx && cloud->particles().size() < n; ++i)
        {
            cloud->addParticle
            (
                vector(d*(i + 0.5), d*(j + 0.5), d*(k + 0.5) - 1e-6), Zero, d, 0
            );
        }
        settle(*cloud, d, 0.2);
    }
    else if (bed == "poly10")
    {
        // Random sequential addition in a cube (solids fraction 0.4),
        // largest first, then compacted by gravity
        const scalar dMin = 0.2e-3, dMax = 2.0e-3, dMean = 1.1e-3;
        std::vector<scalar> ds(n);
        scalar vol = 0;
        for (scalar& d : ds)
        {
            d = dMin + (dMax - dMin)*u(gen);
            vol += constant::mathematical::pi/6*d*d*d;
        }
        std::sort(ds.rbegin(), ds.rend());
        const scalar L = std::cbrt(vol/0.4);
        IStringStream is(physics(0.3*dMean, boxWalls(L, L)));
        cloud.reset(new dem::demCloud(dictionary(is), vector(0, 0, -9.81)));
        const scalar H = L;
        // Grid of cells of dMax for the overlap check
        const label nc = label(L/dMax) + 1, ncz = label(H/dMax) + 1;
        std::vector<std::vector<label>> cells(nc*nc*ncz);
        std::vector<vector> xs;
        for (const scalar d : ds)
        {
            for (label attempt = 0; attempt < 100000; ++attempt)
            {
                const vector x
                (
                    0.5*d + (L - d)*u(gen), 0.5*d + (L - d)*u(gen),
                    0.5*d + (H - d)*u(gen)
                );
                const label ci = label(x.x()/dMax), cj = label(x.y()/dMax);
                const label ck = label(x.z()/dMax);
                bool ok = true;
                for (label a = max(ci - 1, 0); ok && a <= min(ci + 1, nc - 1); ++a)
                for (label b = max(cj - 1, 0); ok && b <= min(cj + 1, nc - 1); ++b)
                for (label c = max(ck - 1, 0); ok && c <= min(ck + 1, ncz - 1); ++c)
                {
                    for (const label o : cells[(a*nc + b)*ncz + c])
                    {
                        const scalar dc = 0.5*(d + ds[o]);
                        if (magSqr(xs[o] - x) < dc*dc) { ok = false; break; }
                    }
                }
                if (ok)
                {
                    cells[(ci*nc + cj)*ncz + ck].push_back(label(xs.size()));
                    xs.push_back(x);
                    cloud->addParticle(x, Zero, d, 0);
                    break;
                }
            }
        }
        n = cloud->particles().size();
        settle(*cloud, dMean, 0.1);
    }
    else if (bed == "hopper")
    {
        const fileName stl = args.getOrDefault<fileName>
        (
            "surface", "constant/triSurface/hopper.stl"
        );
        const scalar d = 0.68e-3;
        IStringStream is
        (
            physics
            (
                0.3*d,
                "hopper { type triSurface; file \"" + stl + "\";"
                " material steel; }"
                " gate { type plane; point (0 0 0); normal (0 0 1);"
                " material steel; }"
            )
        );
        cloud.reset(new dem::demCloud(dictionary(is), vector(0, 0, -9.81)));
        // Lattice inside the cone and cylinder (r < local radius - d)
        for (label k = 0; cloud->particles().size() < n && k < 10000; ++k)
        {
            const scalar z = 0.002 + d*(k + 0.5);
            const scalar R =
                (z < 0.052 ? 0.0025 + (z - 0.002)*0.55 : 0.03) - d;
            const label m = label(R/d);
            for (label j = -m; j <= m && cloud->particles().size() < n; ++j)
            for (label i = -m; i <= m && cloud->particles().size() < n; ++i)
            {
                const vector x(d*i, d*j, z);
                if (sqr(x.x()) + sqr(x.y()) < sqr(R))
                {
                    cloud->addParticle(x, Zero, d, 0);
                }
            }
        }
        settle(*cloud, d, 0.3);
    }
    else
    {
        FatalErrorInFunction << "Unknown bed " << bed << exit(FatalError);
    }

    const double bytes = (rssBytes() - rss0)/n;
    const label builds0 = cloud->search().nBuilds();
    clockTime clock;
    const std::clock_t cpu0 = std::clock();
    for (label s = 0; s < steps; ++s) cloud->step();
    const scalar wall = clock.elapsedTime();
    const scalar cpu = scalar(std::clock() - cpu0)/CLOCKS_PER_SEC;

    Info<< "demBench: bed " << bed << ", " << n << " particles, "
        << steps << " steps, dt " << cloud->deltaT() << " s, "
        << scalar(cloud->search().nPairs())/n << " listed pairs per particle, "
        << cloud->search().nBuilds() - builds0 << " list builds, "
        << cloud->search().nLevels() << " levels" << nl
        << "demBench: " << scalar(n)*steps/wall << " particle-steps/s "
        << "(wall clock; " << scalar(n)*steps/cpu << " per CPU second), "
        << bytes << " bytes per particle (resident), wall " << wall << " s"
        << endl;
    return 0;
}
