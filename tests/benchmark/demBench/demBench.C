/*---------------------------------------------------------------------------*\
Application
    demBench

Description
    Timed benchmark of the DEM engine (not a pass/fail test) on beds built
    the way peers build theirs: random non-overlapping placement at rest
    (largest first, multi-level placementGrid), settled under gravity,
    cached in a checkpoint, then a fixed number of steps timed from the
    cached bed in a fresh process. Prints particle-steps per second (wall
    and per CPU second), bytes per particle, listed pairs and contacts per
    particle, the CPU split (pairs, walls, lists, integration and the
    rest) and the settings, as one line of key=value a script can read
    ("demBench-result ..."; startMeanSpeed below 1e-3 m/s: a bed at rest).

    Physics (comparable with other codes): linear spring-dashpot with
    tangential history, kn = 250 N/m, kt = 2/7 kn, e = 0.5, friction 0.5,
    density 2500 kg/m^3, gravity, time step 1/20 of the collision time of
    the smallest pair, Verlet skin 0.3 of the number-mean diameter.
    Settling uses 1/10 of the collision time (not timed). A poly bed
    settles under 5 g (-settleGravity) until its mass-weighted rms speed
    is below sqrt(5) mm/s, the added gravity is then ramped down to zero
    over 0.01 s (-settleRamp) and the bed settles on at g until its mean
    speed is below 1 mm/s, or -settleCpu CPU seconds (fines percolating
    through the skeleton keep the mean speed up long after the skeleton is
    at rest; startMeanSpeed and startMassRmsSpeed say which): the
    compaction from the placement's solids fraction is sqrt(5) times
    faster, and the bed timed is under the real gravity.

    Beds:
      mono       d = 0.68 mm, 1e5 beads placed at solids fraction 0.3 in a
                 3 cm x 3 cm flat-walled box (open top), poured and settled
                 until the mean speed is below 1 mm/s
      polyR      R = 10, 20, 50: d uniform over [2 mm/R, 2 mm] by number
                 (-basis number) or by volume (-basis volume), 2e4 beads
                 placed at the highest solids fraction random placement
                 reaches (0.45 by number, 0.4 by volume) in a box of
                 footprint min(3 cm, settled height) and settled as above
                 (at the time step of the smallest pair this takes 1e5 to
                 1e6 steps: a bed cut short by -settleSteps is not at
                 rest, and its startMeanSpeed says so)
      hopper     15540 beads of 0.68 mm poured into the 6 cm hopper STL of
                 hopperMonodisperse (the gate plane at z = 0 closed), at
                 rest
      discharge  the settled hopper bed with the gate open: particles below
                 z = -2 cm are removed (lists rebuilt as they leave); the
                 rate counts the particles present at each step

Usage
    demBench [-bed mono|poly10|poly20|poly50|hopper|discharge]
             [-basis number|volume] [-n N] [-steps S] [-settleSteps S]
             [-packing FILE] [-box L] [-surface STL] [-cache DIR] [-insertOnly]
             [-ratio R] [-skin S] [-settleGravity G] [-settleRamp T] [-settleCpu S]
             [-write FILE]

    -insertOnly times the placement alone (CPU seconds per particle).
    -packing FILE times the particles of any checkpoint (each of its
    phases with the bench's material at its density) in the bed's walls
    (a box of footprint -box, 3 cm by default, or the hopper): the same
    bed can be timed by other codes and by this one. -skin S: the timed
    run's Verlet skin, S times the number-mean diameter.
    -write FILE writes a checkpoint of the bed after the timed steps (to
    compare two builds' particles).

    Memory, per particle of the timed bed: bytesPerParticle is the growth
    of the resident memory from before the cloud is made to the end of the
    timed steps (it includes what the allocator keeps of freed transients),
    peakBytesPerParticle the peak of it (VmHWM, reset before the cloud is
    made), loadedBytesPerParticle the growth after loading the packing,
    heapBytesPerParticle the allocator's bytes in use (glibc mallinfo2),
    structureBytesPerParticle the sum of the engine's structures from
    their containers' capacities (demCloud::memoryUsage), each listed as
    mem.<structure>= (mem.rebuild.*: the last rebuild's transients, not in
    the sum).
\*---------------------------------------------------------------------------*/
#include "argList.H"
#include "demCloud.H"
#include "demCheckpoint.H"
#include "placementGrid.H"
#include "particleForce.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "clockTime.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"
#include <ctime>
#include <fstream>
#include <functional>
#include <random>
#include <unistd.h>
#include <malloc.h>

using namespace Foam;

namespace
{

const scalar pi = constant::mathematical::pi;

//- Largest diameter of the poly beds [m]
const scalar polyDMax = 2e-3;

//- Mean speed below which a bed is at rest [m/s]
const scalar restSpeed = 1e-3;

//- Bottom of the hopper's outlet tube, where the gate plane is [m]
const scalar hopperOutletZ = 0;

//- Particles below this height leave the discharging hopper [m]
const scalar hopperDrainZ = -0.02;

//- Resident memory of this process [bytes]
double rssBytes()
{
    std::ifstream f("/proc/self/statm");
    double pages = 0, rss = 0;
    f >> pages >> rss;
    return rss*sysconf(_SC_PAGESIZE);
}

//- Peak resident memory since the last resetPeakRss() [bytes] (VmHWM)
double peakRssBytes()
{
    std::ifstream f("/proc/self/status");
    std::string key;
    double kB = 0;
    while (f >> key)
    {
        if (key == "VmHWM:")
        {
            f >> kB;
            break;
        }
    }
    return 1024*kB;
}

//- Restart the peak of peakRssBytes() from the current resident memory
void resetPeakRss()
{
    std::ofstream f("/proc/self/clear_refs");
    f << "5" << std::endl;
}

//- Bytes the allocator has handed out and not had back (glibc)
double heapInUseBytes()
{
    const struct mallinfo2 mi = mallinfo2();
    return double(mi.uordblks) + double(mi.hblkhd);
}

double cpuSeconds()
{
    return double(std::clock())/CLOCKS_PER_SEC;
}

//- The bench's phases: one, glass at 2500 kg/m^3
const std::vector<std::pair<std::string, scalar>> benchPhases{{"glass", 2500}};

std::string physics
(
    const scalar skin,
    const std::string& walls,
    const label collisionTimeRatio,
    const std::vector<std::pair<std::string, scalar>>& phases = benchPhases
)
{
    OStringStream os;
    os  << "contactModel linearSpringDashpot;"
        << " collisionTimeRatio " << collisionTimeRatio << "; skin " << skin
        << "; phases {";
    for (const auto& ph : phases)
    {
        os  << ' ' << ph.first.c_str() << " { density " << ph.second
            << "; kn 250; restitution 0.5; friction 0.5; }";
    }
    os  << " }"
        << " wallMaterials { steel { kn 250; restitution 0.5; friction 0.5; } }"
        << " walls { " << walls.c_str() << " }";
    return os.str();
}

std::string boxWalls(const scalar L)
{
    OStringStream os;
    os  << " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
        << " x1 { type plane; point (" << L << " 0 0); normal (-1 0 0); material steel; }"
        << " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
        << " y1 { type plane; point (0 " << L << " 0); normal (0 -1 0); material steel; }"
        << " z0 { type plane; point (0 0 0); normal (0 0 1); material steel; }";
    return os.str();
}

std::string hopperWalls(const fileName& stl, const bool gate)
{
    std::string w =
        "hopper { type triSurface; file \"" + stl + "\"; material steel; }";
    if (gate)
    {
        OStringStream os;
        os  << " gate { type plane; point (0 0 " << hopperOutletZ
            << "); normal (0 0 1); material steel; }";
        w += os.str();
    }
    return w;
}

//- Radius of the hopper (hopperMonodisperse: tube 5 mm to z = 2 mm, cone
//  to 6 cm at z = 5.2 cm, cylinder above) at height z [m]
scalar hopperRadius(const scalar z)
{
    if (z < 0.002) return 0.0025;
    return z < 0.052 ? 0.0025 + (z - 0.002)*0.55 : 0.03;
}

//- Diameters of a bed, largest first
std::vector<scalar> sizes
(
    const word& bed,
    const word& basis,
    const label n,
    std::mt19937_64& gen
)
{
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<scalar> ds(n, 0.68e-3);
    if (bed.substr(0, 4) == "poly")
    {
        const scalar ratio = readScalar(IStringStream(bed.substr(4))());
        const scalar dMin = polyDMax/ratio;
        for (scalar& d : ds)
        {
            if (basis == "number")
            {
                d = dMin + (polyDMax - dMin)*u(gen);
            }
            else
            {
                // Uniform by volume: number density ~ d^-3, by inversion
                const scalar a = 1/sqr(dMin), b = 1/sqr(polyDMax);
                d = 1/std::sqrt(a - (a - b)*u(gen));
            }
        }
    }
    std::sort(ds.rbegin(), ds.rend());
    return ds;
}

scalar totalVolume(const std::vector<scalar>& ds)
{
    scalar v = 0;
    for (const scalar d : ds) v += pi/6*d*d*d;
    return v;
}

//- Random sequential placement, largest first, in a region given by a
//  point sampler; returns the CPU seconds per particle placed
scalar place
(
    dem::demCloud& cloud,
    const std::vector<scalar>& ds,
    const std::function<bool(scalar, vector&)>& sample
)
{
    const scalar t0 = cpuSeconds();
    dem::placementGrid grid(ds.front());
    label nFailed = 0;
    for (const scalar d : ds)
    {
        vector x;
        label attempt = 0;
        for (; attempt < 1000000; ++attempt)
        {
            if (sample(0.5*d, x) && !grid.overlaps(x, 0.5*d)) break;
        }
        if (attempt == 1000000)
        {
            ++nFailed;
            continue;
        }
        grid.add(x, 0.5*d);
        cloud.addParticle(x, Zero, d, 0);
    }
    if (nFailed)
    {
        FatalErrorInFunction
            << nFailed << " of " << ds.size() << " particles found no room"
            << exit(FatalError);
    }
    return (cpuSeconds() - t0)/ds.size();
}

scalar meanSpeed(const dem::particleStore& p)
{
    scalar s = 0;
    for (label i = 0; i < p.nOwned(); ++i) s += mag(p.U()[i]);
    return s/max(p.nOwned(), 1);
}

//- Root mean square speed weighted by mass, sqrt(2 E_kin/M) [m/s]: the
//  motion of the bed's mass (fines percolating through a skeleton at rest
//  count little)
scalar massRmsSpeed(const dem::particleStore& p)
{
    scalar e = 0, m = 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        e += p.m()[i]*magSqr(p.U()[i]);
        m += p.m()[i];
    }
    return std::sqrt(e/max(m, VSMALL));
}

//- Gravity added during settling, (factor) m g on every particle: a bed
//  settles under G g (factor G - 1) and the factor is then ramped to zero
class settlingGravity
:
    public dem::particleForce
{
    const vector g_;
    scalar factor_;

public:

    explicit settlingGravity(const vector& g)
    :
        particleForce("settlingGravity"),
        g_(g),
        factor_(0)
    {}

    void setFactor(const scalar f) { factor_ = f; }

    dem::forceSuSp calcCoupled
    (
        const dem::particleStore& p,
        const label i
    ) const override
    {
        return {factor_*p.m()[i]*g_, 0};
    }

    void addCoupled
    (
        const dem::particleStore& p,
        vector* Su,
        scalar* /*Sp*/
    ) const override
    {
        const scalar* m = p.m();
        for (label i = 0; i < p.nOwned(); ++i) Su[i] += factor_*m[i]*g_;
    }
};

//- Settle: under G g (extra: the added gravity, null if G = 1) until the
//  mass-weighted rms speed is below sqrt(G) restSpeed after the fall time
//  at G g, the added gravity then ramped linearly to zero over tRamp,
//  then at g until the mean speed is below restSpeed (checked every 200
//  steps), or maxSteps in all, or, once at g, when the settling has
//  taken maxCpu CPU seconds (maxCpu > 0); true if at rest
bool settle
(
    dem::demCloud& cloud,
    settlingGravity* extra,
    const scalar G,
    const scalar H,
    const scalar tRamp,
    const label maxSteps,
    const scalar maxCpu
)
{
    const scalar t0 = cloud.time();
    const scalar cpu0 = cpuSeconds();
    label s = 0;
    // 0: under G g, 1: ramp, 2: at g
    int phase = extra ? 0 : 2;
    scalar tPhase = t0 + std::sqrt(2*H/(G*9.81));
    bool rest = false;
    while (s < maxSteps)
    {
        if (phase == 1)
        {
            const scalar f = (tPhase - cloud.time())/tRamp;
            extra->setFactor((G - 1)*max(f, scalar(0)));
            if (f <= 0)
            {
                phase = 2;
                tPhase = cloud.time();
            }
        }
        cloud.step();
        ++s;
        if (s % 20000 == 0)
        {
            Info<< "demBench: settling step " << s << ", t = "
                << cloud.time() << " s, phase " << phase << ", mean speed "
                << meanSpeed(cloud.particles()) << " m/s, by mass "
                << massRmsSpeed(cloud.particles()) << " m/s, "
                << cpuSeconds() - cpu0 << " CPU s" << endl;
        }
        if (s % 200 || cloud.time() < tPhase) continue;
        if (phase == 0 && massRmsSpeed(cloud.particles()) < std::sqrt(G)*restSpeed)
        {
            Info<< "demBench: at rest under " << G << " g at t = "
                << cloud.time() << " s (" << s << " steps), max overlap/d "
                << cloud.maxOverlapRatio() << "; ramp to g over " << tRamp
                << " s" << endl;
            phase = 1;
            tPhase = cloud.time() + tRamp;
        }
        else if (phase == 2 && meanSpeed(cloud.particles()) < restSpeed)
        {
            rest = true;
            break;
        }
        else if (phase == 2 && maxCpu > 0 && cpuSeconds() - cpu0 > maxCpu)
        {
            break;
        }
    }
    Info<< "demBench: settled " << s << " steps to t = " << cloud.time()
        << " s (" << (rest ? "at rest" : "step or CPU limit")
        << "), mean speed " << meanSpeed(cloud.particles())
        << " m/s, by mass " << massRmsSpeed(cloud.particles())
        << " m/s, max overlap/d "
        << cloud.maxOverlapRatio() << ", " << cpuSeconds() - cpu0
        << " CPU s" << endl;
    return rest;
}

//- Pair contacts (overlapping listed pairs) in the current lists
label nPairContacts(const dem::demCloud& cloud)
{
    const dem::particleStore& p = cloud.particles();
    const label* pr = cloud.search().pairs();
    label c = 0;
    for (label k = 0; k < cloud.search().nPairs(); ++k)
    {
        const label i = pr[2*k], j = pr[2*k + 1];
        if (mag(p.x()[i] - p.x()[j]) < 0.5*(p.d()[i] + p.d()[j])) ++c;
    }
    return c;
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("bed", "name", "mono (default), poly10, poly20, poly50, hopper, discharge");
    argList::addOption("basis", "word", "number (default) or volume: poly size distribution");
    argList::addOption("n", "N", "particles (1e5 mono, 5e4 poly, 15540 hopper)");
    argList::addOption("steps", "S", "timed steps (1000; 20000 discharge)");
    argList::addOption("settleSteps", "S", "most settling steps (1e8)");
    argList::addOption("packing", "file", "time the particles of this checkpoint");
    argList::addOption("box", "L", "box footprint for -packing [m] (0.03)");
    argList::addOption("surface", "file", "hopper STL (constant/triSurface/hopper.stl)");
    argList::addOption("cache", "dir", "folder of the settled beds (demBenchCache)");
    argList::addBoolOption("insertOnly", "time the placement of the bed only");
    argList::addOption("ratio", "R", "collisionTimeRatio of the timed run (20)");
    argList::addOption("skin", "S", "Verlet skin of the timed run per number-mean diameter, (0, 10] (0.3)");
    argList::addOption("settleGravity", "G", "gravity factor while settling, [1, 100] (5 poly, 1 else)");
    argList::addOption("settleRamp", "T", "time over which G g is ramped to g, (0, 1] s (0.01)");
    argList::addOption("settleCpu", "S", "settling CPU seconds after which it stops once at g (0: none)");
    argList::addOption("write", "file", "write a checkpoint of the bed after the timed steps");
    argList args(argc, argv, false, false, false);
    const word bed = args.getOrDefault<word>("bed", "mono");
    const word basis = args.getOrDefault<word>("basis", "number");
    const bool poly = bed.substr(0, 4) == "poly";
    const bool hopper = bed == "hopper" || bed == "discharge";
    if
    (
        !(bed == "mono" || bed == "poly10" || bed == "poly20"
       || bed == "poly50" || hopper)
     || !(basis == "number" || basis == "volume")
    )
    {
        FatalErrorInFunction
            << "Unknown -bed " << bed << " or -basis " << basis
            << exit(FatalError);
    }
    const label steps = args.getOrDefault<label>
    (
        "steps", bed == "discharge" ? 20000 : 1000
    );
    const label n = args.getOrDefault<label>
    (
        "n", poly ? 20000 : (hopper ? 15540 : 100000)
    );
    const scalar settleG =
        args.getOrDefault<scalar>("settleGravity", poly ? 5 : 1);
    const scalar settleRamp = args.getOrDefault<scalar>("settleRamp", 0.01);
    const scalar settleCpu = args.getOrDefault<scalar>("settleCpu", 0);
    const label settleSteps = args.getOrDefault<label>("settleSteps", 100000000);
    const fileName stl = args.getOrDefault<fileName>
    (
        "surface", "constant/triSurface/hopper.stl"
    );
    const fileName cacheDir =
        args.getOrDefault<fileName>("cache", "demBenchCache");
    if
    (
        steps < 1 || n < 1 || settleSteps < 0 || settleG < 1 || settleG > 100
     || settleRamp <= 0 || settleRamp > 1 || settleCpu < 0
    )
    {
        FatalErrorInFunction
            << "-steps and -n must be >= 1, -settleSteps >= 0, -settleGravity"
            << " in [1, 100], -settleRamp in (0, 1], -settleCpu >= 0"
            << exit(FatalError);
    }

    std::mt19937_64 gen(1);
    std::vector<scalar> ds(sizes(bed, basis, n, gen));
    const scalar vol = totalVolume(ds);
    const scalar dMean = [&]{ scalar s = 0; for (scalar d : ds) s += d; return s/n; }();
    // Footprint: 3 cm, or the settled height (solids fraction 0.6) if less
    scalar L = args.getOrDefault<scalar>
    (
        "box", min(0.03, std::cbrt(vol/0.6))
    );
    const std::string bedName =
        std::string(hopper ? "hopper" : bed.c_str())
      + (poly ? "_" + std::string(basis) : std::string())
      + "_" + std::to_string(n)
      + (settleG != 1 ? "_g" + name(settleG) : std::string());
    fileName packing;
    scalar insertCpu = -1;

    if (args.found("packing"))
    {
        packing = args.get<fileName>("packing").expand();
        L = args.getOrDefault<scalar>("box", 0.03);
    }
    else
    {
        packing = cacheDir/fileName("demBench_" + bedName + ".h5");
        const bool insertOnly = args.found("insertOnly");
        if (insertOnly || !isFile(packing))
        {
            // Place and settle (not timed), cache, then time in a fresh
            // process (the memory figure is then the timed bed's)
            mkDir(cacheDir);
            const std::string walls = hopper ? hopperWalls(stl, true) : boxWalls(L);
            const dictionary settleDict(IStringStream(physics(0.3*dMean, walls, 10))());
            dem::demCloud cloud(settleDict, vector(0, 0, -9.81));
            settlingGravity* extra = nullptr;
            if (settleG != 1)
            {
                extra = new settlingGravity(vector(0, 0, -9.81));
                extra->setFactor(settleG - 1);
                cloud.addForce(autoPtr<dem::particleForce>(extra));
            }
            std::uniform_real_distribution<double> u(0, 1);
            scalar H = 0;
            if (hopper)
            {
                // Fill the cone from the tube up to the height holding
                // the beads at solids fraction 0.3
                H = 0.002;
                for (scalar v = 0; v < vol/0.3; H += 1e-4)
                {
                    v += pi*sqr(hopperRadius(H))*1e-4;
                }
                insertCpu = place
                (
                    cloud, ds,
                    [&](scalar r, vector& x)
                    {
                        const scalar R = 0.03;
                        x = vector
                        (
                            R*(2*u(gen) - 1), R*(2*u(gen) - 1),
                            0.002 + r + (H - 0.002 - 2*r)*u(gen)
                        );
                        // Clear of the cone by r (its wall is at 61
                        // degrees from the horizontal: normal distance)
                        const scalar room = hopperRadius(x.z()) - 1.15*r;
                        return sqr(x.x()) + sqr(x.y()) < sqr(room) && room > 0;
                    }
                );
            }
            else
            {
                // Mono: a pour from solids fraction 0.3; poly: the
                // highest fraction placement reaches, then compaction
                H = vol/(L*L*(poly ? (basis == "number" ? 0.45 : 0.4) : 0.3));
                insertCpu = place
                (
                    cloud, ds,
                    [&](scalar r, vector& x)
                    {
                        x = vector
                        (
                            r + (L - 2*r)*u(gen), r + (L - 2*r)*u(gen),
                            r + (H - 2*r)*u(gen)
                        );
                        return true;
                    }
                );
            }
            Info<< "demBench: placed " << n << " particles below z = " << H
                << " m, " << insertCpu*1e6 << " us CPU per particle" << endl;
            if (insertOnly)
            {
                std::cout
                    << "demBench-insert bed=" << bed << " basis="
                    << (poly ? basis : "-") << " n=" << n
                    << " cpuPerParticle=" << insertCpu << std::endl;
                return 0;
            }
            settle(cloud, extra, settleG, H, settleRamp, settleSteps, settleCpu);
            demCheckpoint::write(packing, cloud, nullptr, settleDict);
            Info<< "demBench: cached the settled bed in " << packing << endl;
            execv("/proc/self/exe", argv);
            FatalErrorInFunction << "Cannot re-execute " << argv[0]
                << exit(FatalError);
        }
    }

    // Timed run, from the packing (particles, velocities; no histories);
    // the skin from the packing's number-mean diameter
    // and its phases (a run's checkpoint: each of its phases with the
    // bench's material at the phase's density)
    scalar dMeanPacked = 0;
    std::vector<std::pair<std::string, scalar>> phases;
    {
        const demCheckpoint::data d(demCheckpoint::read(packing));
        for (label i = 0; i < d.size(); ++i)
        {
            dMeanPacked += d.particles.d()[i]/d.size();
        }
        for (size_t k = 0; k < d.phaseNames.size(); ++k)
        {
            phases.emplace_back(d.phaseNames[k], d.phaseDensity[k]);
        }
    }
    const double rss0 = rssBytes();
    const double heap0 = heapInUseBytes();
    resetPeakRss();
    const std::string walls =
        hopper ? hopperWalls(stl, bed == "hopper") : boxWalls(L);
    const label ratio = args.getOrDefault<label>("ratio", 20);
    const scalar skinRatio = args.getOrDefault<scalar>("skin", 0.3);
    if (skinRatio <= 0 || skinRatio > 10)
    {
        FatalErrorInFunction
            << "-skin " << skinRatio << " is not in (0, 10]" << exit(FatalError);
    }
    const dictionary dict
    (
        IStringStream(physics(skinRatio*dMeanPacked, walls, ratio, phases))()
    );
    dem::demCloud cloud(dict, vector(0, 0, -9.81));
    const dictionary packDict(IStringStream("file \"" + packing + "\";")());
    const label n0 = demCheckpoint::addPacking(packDict, cloud);
    const double rssLoaded = rssBytes();
    dem::particleStore& p = cloud.particles();
    const scalar startSpeed = meanSpeed(p);
    const scalar startMassSpeed = massRmsSpeed(p);
    scalar dMin = p.d()[0], dMax = p.d()[0];
    for (label i = 0; i < n0; ++i)
    {
        dMin = min(dMin, p.d()[i]);
        dMax = max(dMax, p.d()[i]);
    }

    cloud.step();
    cloud.profile();
    const label builds0 = cloud.search().nBuilds();
    label particleSteps = 0;
    clockTime clock;
    const double cpu0 = cpuSeconds();
    for (label s = 0; s < steps; ++s)
    {
        particleSteps += p.nOwned();
        cloud.step();
        if (bed == "discharge")
        {
            for (label i = p.nOwned() - 1; i >= 0; --i)
            {
                if (p.x()[i].z() < hopperDrainZ) cloud.removeParticle(i);
            }
        }
    }
    const scalar wall = clock.elapsedTime();
    const scalar cpu = cpuSeconds() - cpu0;
    const double bytes = (rssBytes() - rss0)/n0;
    const double peakBytes = (peakRssBytes() - rss0)/n0;
    const double loadedBytes = (rssLoaded - rss0)/n0;
    const double heapBytes = (heapInUseBytes() - heap0)/n0;
    // Per structure (containers' capacities); rebuild.*: transient
    const dem::memoryList mem(cloud.memoryUsage());
    double structBytes = 0;
    OStringStream memLine, memTable;
    for (const auto& e : mem)
    {
        const double b = double(e.second)/n0;
        memLine << " mem." << e.first.c_str() << '=' << b;
        if (e.first.compare(0, 8, "rebuild.") != 0) structBytes += b;
        if (b >= 0.05) memTable << ' ' << e.first.c_str() << ' ' << b;
    }
    const dem::demCloud::cpuTimes& ct = cloud.cpuTime();
    const label nNow = max(p.nOwned(), 1);
    const scalar pairsPer = scalar(cloud.search().nPairs())/nNow;
    const scalar contactsPer = 2.0*nPairContacts(cloud)/nNow;
    const scalar wallPer = scalar(cloud.nWallHistories())/nNow;

    Info<< "demBench: bed " << bed
        << (poly ? std::string(" by ") + basis : std::string()).c_str()
        << ", " << n0 << " particles (" << p.nOwned() << " at the end), "
        << steps << " steps, dt " << cloud.deltaT() << " s, d "
        << dMin << " - " << dMax << " m, skin " << cloud.search().skin()
        << " m, " << cloud.search().nLevels() << " levels" << nl
        << "demBench: " << scalar(particleSteps)/cpu
        << " particle-steps per CPU second (" << scalar(particleSteps)/wall
        << " per wall second), " << bytes << " bytes per particle" << nl
        << "demBench: bytes per particle: resident " << bytes << " (after"
        << " loading " << loadedBytes << ", peak " << peakBytes
        << "), allocator in use " << heapBytes << ", engine structures "
        << structBytes << ":" << memTable.str().c_str() << nl
        << "demBench: " << pairsPer << " listed pairs, " << contactsPer
        << " pair contacts (coordination), " << wallPer
        << " wall contacts per particle, "
        << cloud.search().nBuilds() - builds0 << " list builds" << nl
        << "demBench: CPU split: pairs " << 100*ct.pairs/cpu << " %, walls "
        << 100*ct.walls/cpu << " %, lists " << 100*ct.lists/cpu
        << " %, integration and the rest "
        << 100*(cpu - ct.pairs - ct.walls - ct.lists)/cpu << " %" << endl;

    if (args.found("write"))
    {
        const fileName out(args.get<fileName>("write").expand());
        demCheckpoint::write(out, cloud, nullptr, dict);
        Info<< "demBench: wrote " << out << endl;
    }

    // One line for scripts
    std::cout
        << "demBench-result bed=" << bed << " basis=" << (poly ? basis : "-")
        << " packing=" << packing.c_str() << " n=" << n0
        << " nEnd=" << p.nOwned() << " steps=" << steps
        << " collisionTimeRatio=" << ratio
        << " dt=" << cloud.deltaT() << " skin=" << cloud.search().skin()
        << " dMin=" << dMin << " dMax=" << dMax
        << " levels=" << cloud.search().nLevels()
        << " startMeanSpeed=" << startSpeed
        << " startMassRmsSpeed=" << startMassSpeed
        << " particleStepsPerCpuSecond=" << scalar(particleSteps)/cpu
        << " particleStepsPerWallSecond=" << scalar(particleSteps)/wall
        << " cpuSeconds=" << cpu << " wallSeconds=" << wall
        << " bytesPerParticle=" << bytes
        << " peakBytesPerParticle=" << peakBytes
        << " loadedBytesPerParticle=" << loadedBytes
        << " heapBytesPerParticle=" << heapBytes
        << " structureBytesPerParticle=" << structBytes
        << memLine.str().c_str()
        << " listedPairsPerParticle=" << pairsPer
        << " candidatesPerParticle=" << scalar(cloud.search().nCandidates())/max(cloud.search().nParticles(), 1)
        << " contactsPerParticle=" << contactsPer
        << " wallContactsPerParticle=" << wallPer
        << " listBuilds=" << cloud.search().nBuilds() - builds0
        << " cpuPairs=" << ct.pairs << " cpuWalls=" << ct.walls
        << " cpuLists=" << ct.lists
        << " cpuRest=" << cpu - ct.pairs - ct.walls - ct.lists
        << std::endl;
    return 0;
}
