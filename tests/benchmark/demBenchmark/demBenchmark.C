/*---------------------------------------------------------------------------*\
Application
    demBenchmark

Description
    Timed benchmark of the DEM engine (not a pass/fail test): a dense,
    polydisperse, frictional bed of N particles settling in a box under
    gravity. Prints particle-steps per second.

Usage
    demBenchmark [-n N] [-steps S] [-ratio R]
      N particles (default 20000), S timed steps (default 2000),
      R diameter ratio max/min (default 2)
\*---------------------------------------------------------------------------*/
#include "argList.H"
#include "demCloud.H"
#include "IStringStream.H"
#include "clockTime.H"
#include <random>

using namespace Foam;

int main(int argc, char* argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("n", "N", "number of particles (20000)");
    argList::addOption("steps", "S", "timed steps (2000)");
    argList::addOption("ratio", "R", "diameter ratio max/min (2)");
    argList::addOption("settle", "T", "untimed settling time [s] (0.1)");
    argList args(argc, argv, false, false, false);
    const label n = args.getOrDefault<label>("n", 20000);
    const label steps = args.getOrDefault<label>("steps", 2000);
    const scalar ratio = args.getOrDefault<scalar>("ratio", 2);
    const scalar settleTime = args.getOrDefault<scalar>("settle", 0.1);

    const scalar dMin = 1e-3, dMax = ratio*dMin;
    const scalar spacing = 1.01*dMax;
    const label nx = label(std::ceil(std::cbrt(n/2.0)));
    const scalar L = nx*spacing;
    OStringStream os;
    os  << "contactModel linearSpringDashpot;"
        << "phases { glass { density 2500; kn 1000; restitution 0.5;"
        << " friction 0.5; } }"
        << "wallMaterials { steel { kn 1000; restitution 0.5; friction 0.5; } }"
        << "walls {"
        << " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
        << " x1 { type plane; point (" << L << " 0 0); normal (-1 0 0); material steel; }"
        << " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
        << " y1 { type plane; point (0 " << L << " 0); normal (0 -1 0); material steel; }"
        << " z0 { type plane; point (0 0 0); normal (0 0 1); material steel; }"
        << " }";
    IStringStream is(os.str());
    dem::demCloud cloud(dictionary(is), vector(0, 0, -9.81));

    std::mt19937_64 gen(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (label k = 0; cloud.particles().size() < n; ++k)
    for (label j = 0; j < nx && cloud.particles().size() < n; ++j)
    for (label i = 0; i < nx && cloud.particles().size() < n; ++i)
    {
        const scalar d = dMin*std::pow(ratio, u(gen));
        cloud.addParticle
        (
            vector(spacing*(i + 0.5), spacing*(j + 0.5), spacing*(k + 0.5)),
            vector(u(gen) - 0.5, u(gen) - 0.5, u(gen) - 0.5)*0.05, d, 0
        );
    }

    // Let the bed collapse into a packing before timing
    while (cloud.time() < settleTime) cloud.step();
    const label builds0 = cloud.search().nBuilds();
    clockTime clock;
    for (label s = 0; s < steps; ++s) cloud.step();
    const scalar wall = clock.elapsedTime();

    Info<< "demBenchmark: " << n << " particles, diameter ratio " << ratio
        << ", " << steps << " steps, " << cloud.search().nPairs()
        << " listed pairs, " << cloud.search().nBuilds() - builds0
        << " list builds" << nl
        << "demBenchmark: wall " << wall << " s, "
        << steps/wall << " steps/s, "
        << scalar(n)*steps/wall << " particle-steps/s" << endl;
    return 0;
}
