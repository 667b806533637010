/*---------------------------------------------------------------------------*\
Application
    dragBench

Description
    Timed benchmark of the drag laws (not a pass/fail test): the implicit
    coefficients K of N particles with random diameters (0.5-1.5 mm), gas
    fractions (0.35-0.95), slip speeds (0-2 m/s) and size ratios (0.5-1.5)
    in air, by the batch call (one virtual call, the law inlined in the
    loop) and by one virtual call per particle. Prints the CPU time per
    particle of each (getrusage: comparable on a shared machine).

Usage
    dragBench [-n N] [-reps R]
\*---------------------------------------------------------------------------*/
#include "argList.H"
#include "dragModel.H"
#include "IStringStream.H"

#include <random>
#include <sys/resource.h>

using namespace Foam;

namespace
{

//- CPU seconds of this process (user + system)
double cpuSeconds()
{
    rusage r;
    getrusage(RUSAGE_SELF, &r);
    return r.ru_utime.tv_sec + r.ru_stime.tv_sec
      + 1e-6*(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("n", "N", "number of particles (default 100000)");
    argList::addOption("reps", "R", "repetitions (default 50)");
    argList args(argc, argv, false, false, false);

    const label n = args.getOrDefault<label>("n", 100000);
    const label reps = args.getOrDefault<label>("reps", 50);
    const scalar rho = 1.2, mu = 1.8e-5;

    std::mt19937_64 gen(3);
    std::uniform_real_distribution<scalar> u(0, 1);
    scalarList d(n), alpha(n), Ur(n), y(n), K(n);
    for (label i = 0; i < n; ++i)
    {
        d[i] = 5e-4 + 1e-3*u(gen);
        alpha[i] = 0.35 + 0.6*u(gen);
        Ur[i] = 2*u(gen);
        y[i] = 0.5 + u(gen);
    }

    Info<< n << " particles, " << reps << " repetitions; CPU ns per particle"
        << nl << "law                 batch  per-particle" << nl;

    for
    (
        const word name
      : {"SchillerNaumann", "WenYu", "Gidaspow", "DiFelice", "KochHill",
         "BeetstraVanDerHoef"}
    )
    {
        IStringStream is("drag " + name + ";");
        const dictionary dict(is);
        autoPtr<dragModel> law(dragModel::New(dict));

        scalar check = 0;
        double t0 = cpuSeconds();
        for (label r = 0; r < reps; ++r)
        {
            law->K(rho, mu, d, alpha, Ur, y, K);
            check += K[r % n];
        }
        const double tBatch = cpuSeconds() - t0;

        t0 = cpuSeconds();
        for (label r = 0; r < reps; ++r)
        {
            for (label i = 0; i < n; ++i)
            {
                K[i] = law->K(rho, mu, d[i], alpha[i], Ur[i], y[i]);
            }
            check += K[r % n];
        }
        const double tSingle = cpuSeconds() - t0;

        const double scale = 1e9/(double(n)*reps);
        Info<< name.c_str() << "  " << tBatch*scale << "  "
            << tSingle*scale << "  (check " << check << ")" << endl;
    }

    return 0;
}
