// Tests of the particle <-> mesh operations: the void-fraction models
// (centre, divided, kernel) conserve the solid volume and any spread
// quantity to round-off on meshes with cells smaller and larger than the
// particles; divided splits a particle across a face like the spherical
// cap; the kernel is symmetric and normalised; particles outside are
// counted; cell and cellPoint interpolation; bad input.
#include "voidFractionModel.H"
#include "centreVoidFraction.H"
#include "dividedVoidFraction.H"
#include "kernelVoidFraction.H"
#include "particleInterpolation.H"
#include "particleLocator.H"
#include "particleStore.H"
#include "interpolationCellPoint.H"
#include "polyMeshTetDecomposition.H"
#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>

using namespace Foam;

namespace
{

//- The vertices of the box [0 1]x[0 .5]x[0 .25]
const std::string boxVertices
(
    "(0 0 0) (1 0 0) (1 0.5 0) (0 0.5 0)"
    " (0 0 0.25) (1 0 0.25) (1 0.5 0.25) (0 0.5 0.25)"
);

//- A case in a fresh temp dir with a blockMesh block of nx x ny x nz
//  cells, by default the box [0 1]x[0 .5]x[0 .25] of uniform cells, as an
//  fvMesh
class testCase
{
public:

    fileName dir;
    std::unique_ptr<Time> runTime;
    std::unique_ptr<fvMesh> mesh;

    testCase
    (
        const label nx, const label ny, const label nz,
        const std::string& vertices = boxVertices,
        const std::string& grading = "1 1 1"
    )
    {
        char tmpl[] = "/tmp/voidFractionTestXXXXXX";
        dir = mkdtemp(tmpl);
        mkDir(dir/"system");
        const std::string header
        (
            "FoamFile { version 2.0; format ascii; class dictionary;"
        );
        std::ofstream(dir/"system/controlDict")
            << header << " object controlDict; }\n"
               "application none; startFrom startTime; startTime 0;"
               " stopAt endTime; endTime 1; deltaT 0.05;"
               " writeControl timeStep; writeInterval 1;"
               " writeFormat ascii; writePrecision 17;"
               " writeCompression off;"
               " timeFormat general; timePrecision 6;\n";
        std::ofstream(dir/"system/fvSchemes")
            << header << " object fvSchemes; }\n"
               "ddtSchemes { default Euler; }\n"
               "gradSchemes { default Gauss linear; }\n"
               "divSchemes { default none; }\n"
               "laplacianSchemes { default Gauss linear corrected; }\n"
               "interpolationSchemes { default linear; }\n"
               "snGradSchemes { default corrected; }\n";
        std::ofstream(dir/"system/fvSolution")
            << header << " object fvSolution; }\n"
               "solvers {}\n";
        std::ofstream(dir/"system/blockMeshDict")
            << header << " object blockMeshDict; }\n"
               "convertToMeters 1;\n"
               "vertices (" << vertices << ");\n"
               "blocks (hex (0 1 2 3 4 5 6 7) (" << nx << ' ' << ny << ' '
            << nz << ") simpleGrading (" << grading << "));\n"
               "edges ();\n"
               "boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5)"
               " (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );\n";
        const std::string cmd
        (
            "cd " + dir + " && blockMesh > log.blockMesh 2>&1"
        );
        if (std::system(cmd.c_str()) != 0)
        {
            throw std::runtime_error("blockMesh failed in " + dir);
        }
        runTime.reset
        (
            new Time
            (
                Time::controlDictName,
                fileName(dir.path()),
                fileName(dir.name())
            )
        );
        mesh.reset
        (
            new fvMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion,
                    runTime->timeName(),
                    *runTime,
                    IOobject::MUST_READ
                )
            )
        );
    }

    ~testCase()
    {
        mesh.reset();
        runTime.reset();
        rmDir(dir);
    }
};


std::string str(const vector& v)
{
    return "(" + std::to_string(v.x()) + ' ' + std::to_string(v.y()) + ' '
        + std::to_string(v.z()) + ")";
}


dictionary dictFrom(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}


volScalarField makeScalar(const fvMesh& mesh, const word& name)
{
    return volScalarField
    (
        IOobject(name, mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
}


volVectorField makeVector(const fvMesh& mesh, const word& name)
{
    return volVectorField
    (
        IOobject(name, mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimless, Zero)
    );
}


//- n random particles with diameters in [dMin, dMax] in a box 10% larger
//  than the mesh (some outside)
void fill
(
    dem::particleStore& p,
    const label n,
    const scalar dMin,
    const scalar dMax,
    const unsigned seed = 1
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (label i = 0; i < n; ++i)
    {
        const vector x(1.2*u(gen) - 0.1, 0.6*u(gen) - 0.05, 0.3*u(gen) - 0.025);
        p.add(x, Zero, Zero, dMin + (dMax - dMin)*u(gen), 0, 2500);
    }
}


//- Solid volume, a spread force and a spread scalar are conserved;
//  the outside particles are counted
void checkConservation
(
    const word& type,
    const label nx, const label ny, const label nz,
    const scalar dMin, const scalar dMax,
    const label n
)
{
    SCOPED_TRACE(type + " on " + std::to_string(nx) + " cells in x");
    testCase c(nx, ny, nz);
    const fvMesh& mesh = *c.mesh;
    dem::particleStore p;
    fill(p, n, dMin, dMax);

    particleLocator locator(mesh);
    const label nOutLocated = locator.locate(p);
    autoPtr<voidFractionModel> vf = voidFractionModel::New
    (
        dictFrom("type " + type + ";"), mesh, locator
    );
    const label nOut = vf->weights(p);
    EXPECT_EQ(nOut, nOutLocated);
    EXPECT_EQ(vf->nOutside(), nOut);
    ASSERT_EQ(vf->size(), n);

    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    List<vector> F(n);
    scalarList q(n);
    scalar Vp = 0;
    vector Fsum(Zero);
    scalar Fmag = 0, qSum = 0, qMag = 0;
    label nOutExpected = 0;
    for (label i = 0; i < n; ++i)
    {
        F[i] = vector(u(gen), u(gen), u(gen));
        q[i] = u(gen);
        const bool in = (mesh.findCell(p.x()[i]) >= 0);
        nOutExpected += !in;
        if (in)
        {
            Vp += constant::mathematical::pi/6*pow3(p.d()[i]);
            Fsum += F[i];
            Fmag += mag(F[i]);
            qSum += q[i];
            qMag += mag(q[i]);
        }

        // Weights of a particle: non-negative, summing to 1
        const SubList<scalar> w = vf->particleWeights(i);
        if (in)
        {
            scalar sum = 0;
            for (const scalar wk : w)
            {
                EXPECT_GE(wk, 0);
                sum += wk;
            }
            EXPECT_NEAR(sum, 1, 1e-14) << i;
        }
        else
        {
            EXPECT_EQ(w.size(), 0) << i;
        }
    }
    EXPECT_EQ(nOut, nOutExpected);
    EXPECT_GT(nOut, 0);
    EXPECT_LT(nOut, n/2);

    volScalarField alphaP(makeScalar(mesh, "alphaP"));
    vf->alphaP(alphaP);
    const scalar solid = gSum(alphaP.primitiveField()*mesh.V().field());
    EXPECT_NEAR(solid/Vp, 1, 1e-12);
    EXPECT_GE(gMin(alphaP.primitiveField()), 0);

    volVectorField f(makeVector(mesh, "f"));
    vf->spread(F.cdata(), f);
    const vector fSum = gSum(f.primitiveField()*mesh.V().field());
    EXPECT_LT(mag(fSum - Fsum), 1e-12*Fmag);

    volScalarField s(makeScalar(mesh, "s"));
    vf->spread(q.cdata(), s);
    EXPECT_NEAR(gSum(s.primitiveField()*mesh.V().field()), qSum, 1e-12*qMag);

    // Weights are recomputed, not accumulated
    vf->weights(p);
    vf->alphaP(alphaP);
    EXPECT_NEAR(gSum(alphaP.primitiveField()*mesh.V().field())/Vp, 1, 1e-12);
}


//- Analytic fraction of a sphere beyond a plane at distance h (in radii)
scalar capFraction(const scalar h)
{
    const scalar a = 1 - h;
    return a*a*(3 - a)/4;
}

//- The box's interior points moved at random by up to amp cell sizes in
//  each direction (warped faces); the boundary points stay
void distort(fvMesh& mesh, const vector& h, const scalar amp, unsigned seed)
{
    pointField pts(mesh.points());
    const boundBox bb(pts);
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    forAll(pts, i)
    {
        bool onBoundary = false;
        for (direction c = 0; c < 3; ++c)
        {
            onBoundary = onBoundary
             || mag(pts[i][c] - bb.min()[c]) < 1e-9
             || mag(pts[i][c] - bb.max()[c]) < 1e-9;
        }
        if (!onBoundary)
        {
            pts[i] += amp*vector(h.x()*u(gen), h.y()*u(gen), h.z()*u(gen));
        }
    }
    mesh.movePoints(pts);
}

//- A sheared, graded block: every cell an affine image of a box (planar
//  faces, non-orthogonal, non-uniform)
const std::string shearedVertices
(
    "(0 0 0) (1 0 0) (1.15 0.5 0) (0.15 0.5 0)"
    " (0.05 0.025 0.25) (1.05 0.025 0.25) (1.2 0.525 0.25) (0.2 0.525 0.25)"
);

} // End anonymous namespace


// Cells (0.025 m) smaller than the particles (0.04-0.06 m)
TEST(voidFraction, conservedCellsSmaller)
{
    for (const word type : {"centre", "divided", "kernel"})
    {
        checkConservation(type, 40, 20, 10, 0.04, 0.06, 300);
    }
}


// Cells (0.125 m) larger than the particles (0.01-0.02 m)
TEST(voidFraction, conservedCellsLarger)
{
    for (const word type : {"centre", "divided", "kernel"})
    {
        checkConservation(type, 8, 4, 2, 0.01, 0.02, 2000);
    }
}


// centre warns (counts) when particles are larger than their cells
TEST(voidFraction, centreCountsLargeParticles)
{
    testCase c(8, 4, 2);
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    centreVoidFraction vf(dictFrom("type centre;"), mesh, locator);
    const scalar Vc = mesh.V()[0];
    dem::particleStore p;
    p.add(vector(0.3, 0.2, 0.1), Zero, Zero, 0.9*Foam::cbrt(Vc), 0, 2500);
    p.add(vector(0.6, 0.2, 0.1), Zero, Zero, 1.1*Foam::cbrt(Vc), 0, 2500);
    p.add(vector(0.7, 0.3, 0.1), Zero, Zero, 1.2*Foam::cbrt(Vc), 0, 2500);
    locator.locate(p);
    vf.weights(p);
    EXPECT_EQ(vf.nLarge(), 2);
    for (label i = 0; i < 3; ++i)
    {
        ASSERT_EQ(vf.particleCells(i).size(), 1);
        EXPECT_EQ(vf.particleCells(i)[0], mesh.findCell(p.x()[i]));
        EXPECT_EQ(vf.particleWeights(i)[0], 1);
    }
}


// A particle straddling the face x = 0.5 of 0.25 m cubes: the fraction
// beyond it against the spherical cap, over a sweep of the distance h of
// the centre from the face. Tolerances (the satellite-point resolution,
// see dividedVoidFraction.H): at most 4.5/29 at any h, 0.05 on average.
TEST(voidFraction, dividedStraddlingFaceLikeSphericalCap)
{
    testCase c(4, 2, 1);
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    dividedVoidFraction vf(dictFrom("type divided;"), mesh, locator);
    const scalar R = 0.1;

    dem::particleStore p;
    const label nh = 49;
    for (label k = 0; k < nh; ++k)
    {
        const scalar h = (k + 1.0)/(nh + 1) + 0.003;
        p.add(vector(0.5 - h*R, 0.125, 0.125), Zero, Zero, 2*R, 0, 2500);
    }
    locator.locate(p);
    EXPECT_EQ(vf.weights(p), 0);
    EXPECT_EQ(vf.nPointsOutside(), 0);

    scalar maxErr = 0, sumErr = 0;
    for (label k = 0; k < nh; ++k)
    {
        const scalar h = (0.5 - p.x()[k].x())/R;
        scalar beyond = 0;
        const SubList<label> cells = vf.particleCells(k);
        const SubList<scalar> w = vf.particleWeights(k);
        for (label e = 0; e < cells.size(); ++e)
        {
            if (mesh.C()[cells[e]].x() > 0.5) beyond += w[e];
        }
        const scalar err = mag(beyond - capFraction(h));
        maxErr = max(maxErr, err);
        sumErr += err;
        EXPECT_EQ(cells.size(), beyond > 0 ? 2 : 1) << h;
    }
    EXPECT_LE(maxErr, 4.5/29);
    EXPECT_LE(sumErr/nh, 0.05);
    EXPECT_GT(maxErr, 0.05) << "the point resolution is visible";

    // Half a sphere beyond a wall: its points' shares stay in its cell
    dem::particleStore q;
    q.add(vector(0.02, 0.125, 0.125), Zero, Zero, 2*R, 0, 2500);
    locator.locate(q);
    vf.weights(q);
    label nBeyondWall = 0;
    for (const vector& o : vf.satelliteOffsets())
    {
        nBeyondWall += (0.02 + R*o.x() < 0);
    }
    EXPECT_EQ(vf.nPointsOutside(), nBeyondWall);
    EXPECT_GT(nBeyondWall, 5);
    ASSERT_EQ(vf.particleCells(0).size(), 1);
    EXPECT_DOUBLE_EQ(vf.particleWeights(0)[0], 1);
}


// Satellite offsets: 29 points, centroid at the centre, isotropic second
// moment, mean square radius within 2% of the sphere's 3/5 R^2 (1.02%)
TEST(voidFraction, dividedPointSet)
{
    testCase c(4, 2, 1);
    particleLocator locator(*c.mesh);
    dividedVoidFraction vf(dictFrom("type divided;"), *c.mesh, locator);
    const List<vector>& o = vf.satelliteOffsets();
    ASSERT_EQ(o.size(), 29);
    vector sum(Zero);
    symmTensor M(Zero);
    for (const vector& v : o)
    {
        sum += v;
        M += sqr(v);
        EXPECT_LT(mag(v), 1);
    }
    EXPECT_LT(mag(sum), 1e-14);
    EXPECT_NEAR(M.xx(), M.yy(), 1e-14);
    EXPECT_NEAR(M.xx(), M.zz(), 1e-14);
    EXPECT_NEAR(M.xy(), 0, 1e-14);
    EXPECT_NEAR(M.xz(), 0, 1e-14);
    EXPECT_NEAR(M.yz(), 0, 1e-14);
    EXPECT_NEAR(tr(M)/29/0.6, 1, 0.02);
}


// Kernel weights at a cell centre: the Gaussian of the cell-centre
// distance, mirror-symmetric in each direction, summing to 1, zero beyond
// the cut-off; near a wall still summing to 1
TEST(voidFraction, kernelSymmetricAndNormalised)
{
    testCase c(20, 10, 5);
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    kernelVoidFraction vf
    (
        dictFrom("type kernel; bandwidth 1; cutoff 3;"), mesh, locator
    );
    const scalar d = 0.04;
    const scalar sigma = vf.sigma(d);
    EXPECT_DOUBLE_EQ(sigma, d);

    dem::particleStore p;
    const point x0(0.525, 0.225, 0.125);
    p.add(x0, Zero, Zero, d, 0, 2500);
    p.add(vector(0.01, 0.01, 0.01), Zero, Zero, d, 0, 2500);
    locator.locate(p);
    vf.weights(p);

    const SubList<label> cells = vf.particleCells(0);
    const SubList<scalar> w = vf.particleWeights(0);
    ASSERT_GT(cells.size(), 50);
    scalar sum = 0, wOwn = 0;
    for (label e = 0; e < cells.size(); ++e)
    {
        sum += w[e];
        if (cells[e] == mesh.findCell(x0)) wOwn = w[e];
    }
    EXPECT_NEAR(sum, 1, 1e-14);
    ASSERT_GT(wOwn, 0);

    label nInRange = 0;
    forAll(mesh.C(), k)
    {
        nInRange += (mag(mesh.C()[k] - x0) <= 3*sigma);
    }
    EXPECT_EQ(cells.size(), nInRange);

    for (label e = 0; e < cells.size(); ++e)
    {
        const vector r = mesh.C()[cells[e]] - x0;
        EXPECT_NEAR(w[e]/wOwn, Foam::exp(-magSqr(r)/(2*sqr(sigma))), 1e-12);
        for (direction dir = 0; dir < 3; ++dir)
        {
            vector rm = r;
            rm[dir] = -rm[dir];
            const label m = mesh.findCell(x0 + rm);
            label em = -1;
            forAll(cells, e2) { if (cells[e2] == m) em = e2; }
            ASSERT_GE(em, 0) << str(r);
            EXPECT_NEAR(w[em], w[e], 1e-12*w[e]);
        }
    }

    scalar sumWall = 0;
    for (const scalar wk : vf.particleWeights(1)) sumWall += wk;
    EXPECT_NEAR(sumWall, 1, 1e-14);

    // A kernel much narrower than the cells: everything in the own cell
    kernelVoidFraction narrow
    (
        dictFrom("type kernel; bandwidthLength 1e-5;"), mesh, locator
    );
    narrow.weights(p);
    ASSERT_EQ(narrow.particleCells(0).size(), 1);
    EXPECT_EQ(narrow.particleWeights(0)[0], 1);
}


// A particle of 4 cells' diameter: centre puts a solid fraction far above
// 1 into its cell; the kernel gives the Gaussian's peak
// V_p/((2 pi)^(3/2) sigma^3 P3), P3 = P(|r| <= 3 sigma) = 0.970709 for
// the truncated 3D Gaussian (the cell sum differs from the integral by
// 0.2% on these cells of 0.71 sigma: tolerance 1%)
TEST(voidFraction, kernelSmoothsLargeParticle)
{
    testCase c(40, 20, 10);
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    const scalar d = 0.1;
    const scalar Vp = constant::mathematical::pi/6*pow3(d);
    dem::particleStore p;
    p.add(vector(0.5125, 0.2625, 0.1125), Zero, Zero, d, 0, 2500);
    locator.locate(p);
    const label celli = particleLocator::cellField(p).data()[0];
    volScalarField alphaP(makeScalar(mesh, "alphaP"));

    centreVoidFraction centre(dictFrom("type centre;"), mesh, locator);
    centre.weights(p);
    centre.alphaP(alphaP);
    EXPECT_NEAR(alphaP[celli], Vp/mesh.V()[celli], 1e-12);
    EXPECT_GT(alphaP[celli], 30);

    kernelVoidFraction kernel
    (
        dictFrom("type kernel; bandwidth 0.35;"), mesh, locator
    );
    kernel.weights(p);
    kernel.alphaP(alphaP);
    const scalar sigma = 0.35*d;
    const scalar peak =
        Vp/(Foam::pow(constant::mathematical::twoPi, 1.5)*pow3(sigma)*0.970709);
    EXPECT_NEAR(alphaP[celli]/peak, 1, 0.01);
    EXPECT_LT(peak, 0.85);
    EXPECT_DOUBLE_EQ(gMax(alphaP.primitiveField()), alphaP[celli]);
}


// Particles outside the mesh contribute nothing and are counted
TEST(voidFraction, outsideParticlesCounted)
{
    testCase c(8, 4, 2);
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    dem::particleStore p;
    p.add(vector(-0.2, 0.2, 0.1), Zero, Zero, 0.02, 0, 2500);
    p.add(vector(0.5, 0.2, 0.1), Zero, Zero, 0.02, 0, 2500);
    p.add(vector(0.5, 0.7, 0.1), Zero, Zero, 0.02, 0, 2500);
    p.add(vector(0.5, 0.2, 0.3), Zero, Zero, 0.02, 0, 2500);
    locator.locate(p);
    for (const word type : {"centre", "divided", "kernel"})
    {
        autoPtr<voidFractionModel> vf = voidFractionModel::New
        (
            dictFrom("type " + type + ";"), mesh, locator
        );
        EXPECT_EQ(vf->weights(p), 3) << type;
        volScalarField alphaP(makeScalar(mesh, "alphaP"));
        vf->alphaP(alphaP);
        EXPECT_NEAR
        (
            gSum(alphaP.primitiveField()*mesh.V().field()),
            constant::mathematical::pi/6*pow3(0.02),
            1e-12*pow3(0.02)
        ) << type;
    }
}


TEST(voidFraction, badInput)
{
    testCase c(4, 2, 1);
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    const auto make = [&](const std::string& s)
    {
        return voidFractionModel::New(dictFrom(s), mesh, locator);
    };
    EXPECT_THROW(make("type fancy;"), Foam::error);
    EXPECT_THROW(make("bandwidth 1;"), Foam::error);
    EXPECT_THROW(make("type centre; bandwidth 1;"), Foam::error);
    EXPECT_THROW(make("type divided; nPoints 13;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwidth 0;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwidth -1;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwidth 11;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwidthLength 0;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwidthLength 2;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwidth 1; bandwidthLength 0.1;"), Foam::error);
    EXPECT_THROW(make("type kernel; cutoff 0.5;"), Foam::error);
    EXPECT_THROW(make("type kernel; cutoff 6;"), Foam::error);
    EXPECT_THROW(make("type kernel; bandwith 1;"), Foam::error);
    EXPECT_NO_THROW(make("type kernel; bandwidth 10; cutoff 5;"));
    EXPECT_NO_THROW(make("type kernel; bandwidthLength 0.1; cutoff 1;"));

    // weights before locating: no "cell" field
    dem::particleStore p;
    p.add(vector(0.5, 0.2, 0.1), Zero, Zero, 0.02, 0, 2500);
    EXPECT_THROW(make("type centre;")->weights(p), Foam::error);

    EXPECT_THROW(particleInterpolation(dictFrom("interpolation cellPatch;"), mesh), Foam::error);
    EXPECT_EQ(particleInterpolation(dictFrom(""), mesh).scheme(), "cell");
}


// Linear fields: cellPoint is exact at interior points (cells not
// touching the boundary), cell gives the cell value; the pressure
// gradient of a linear p is its slope
TEST(particleInterpolation, linearFieldsCellAndCellPoint)
{
    testCase c(10, 5, 5);
    const fvMesh& mesh = *c.mesh;
    const vector b(2, -3, 0.5);
    const tensor A(1, 2, 3, -1, 0.5, 4, 0, -2, 1);
    const auto fs = [&](const point& x) { return 1.5 + (b & x); };
    const auto fv = [&](const point& x) { return vector(1, 2, 3) + (A & x); };

    volScalarField s(makeScalar(mesh, "s"));
    volVectorField U(makeVector(mesh, "U"));
    forAll(mesh.C(), k)
    {
        s[k] = fs(mesh.C()[k]);
        U[k] = fv(mesh.C()[k]);
    }
    forAll(mesh.boundary(), patchi)
    {
        const vectorField& Cf = mesh.boundary()[patchi].Cf();
        forAll(Cf, facei)
        {
            s.boundaryFieldRef()[patchi][facei] = fs(Cf[facei]);
            U.boundaryFieldRef()[patchi][facei] = fv(Cf[facei]);
        }
    }

    dem::particleStore p;
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    const label n = 500;
    for (label i = 0; i < n; ++i)
    {
        p.add
        (
            vector(0.12 + 0.76*u(gen), 0.12 + 0.26*u(gen), 0.06 + 0.13*u(gen)),
            Zero, Zero, 0.01, 0, 2500
        );
    }
    p.add(vector(2, 0, 0), Zero, Zero, 0.01, 0, 2500);
    particleLocator locator(mesh);
    locator.locate(p);
    const label* cell = particleLocator::cellField(p).data();

    particleInterpolation cellPoint(dictFrom("interpolation cellPoint;"), mesh);
    particleInterpolation cellI(dictFrom("interpolation cell;"), mesh);
    scalarList sp;
    List<vector> Up, gp;
    EXPECT_EQ(cellPoint.interpolate(s, p, sp), 1);
    EXPECT_EQ(cellPoint.interpolate(U, p, Up), 1);
    ASSERT_EQ(sp.size(), n + 1);
    for (label i = 0; i < n; ++i)
    {
        EXPECT_NEAR(sp[i], fs(p.x()[i]), 1e-10) << str(p.x()[i]);
        EXPECT_LT(mag(Up[i] - fv(p.x()[i])), 1e-10) << str(p.x()[i]);
    }
    EXPECT_EQ(sp[n], 0);
    EXPECT_TRUE(Up[n] == vector::zero);

    EXPECT_EQ(cellI.interpolate(s, p, sp), 1);
    EXPECT_EQ(cellI.interpolate(U, p, Up), 1);
    for (label i = 0; i < n; ++i)
    {
        EXPECT_EQ(sp[i], s[cell[i]]);
        EXPECT_TRUE(Up[i] == U[cell[i]]) << i;
    }

    for (particleInterpolation* interp : {&cellPoint, &cellI})
    {
        EXPECT_EQ(interp->interpolateGradient(s, p, gp), 1);
        for (label i = 0; i < n; ++i)
        {
            EXPECT_LT(mag(gp[i] - b), 1e-10) << interp->scheme();
        }
    }
}


// The locator's shortcut (inside every face plane by more than the cell's
// margin: no exact test) gives the cell of the full search
// (polyMesh::findCell, CELL_TETS) on a mesh with warped faces, from the
// right seed, a wrong seed (a walk) and none (the tree); both the shortcut
// and the exact test are taken
TEST(particleLocator, fastLocateExactOnDistortedMesh)
{
    testCase c(8, 6, 5);
    fvMesh& mesh = *c.mesh;
    distort(mesh, vector(1.0/8, 0.5/6, 0.25/5), 0.2, 11);
    particleLocator locator(mesh);

    std::mt19937 gen(13);
    std::uniform_real_distribution<double> u(0, 1);
    dem::particleStore p;
    const label n = 20000;
    for (label i = 0; i < n; ++i)
    {
        p.add
        (
            vector(1.02*u(gen) - 0.01, 0.51*u(gen) - 0.005, 0.255*u(gen) - 0.0025),
            Zero, Zero, 0.01, 0, 2500
        );
    }
    labelList expected(n);
    label nOut = 0;
    for (label i = 0; i < n; ++i)
    {
        expected[i] = mesh.findCell(p.x()[i], polyMesh::CELL_TETS);
        nOut += (expected[i] < 0);
    }
    ASSERT_GT(nOut, 0);

    // No seeds (tree searches), then the right seeds
    EXPECT_EQ(locator.locate(p), nOut);
    const label* cell = particleLocator::cellField(p).data();
    for (label i = 0; i < n; ++i) ASSERT_EQ(cell[i], expected[i]) << i;
    EXPECT_EQ(locator.locate(p), nOut);
    for (label i = 0; i < n; ++i) ASSERT_EQ(cell[i], expected[i]) << i;
    // Most from the seed; a point in its cell's tetrahedra but beyond the
    // plane of a warped face walks on, and the walk or the tree finds it
    EXPECT_GT(locator.nSeedHits(), 9*(n - nOut)/10);
    EXPECT_GT(locator.nExactTests(), 0);
    EXPECT_LT(locator.nExactTests(), (n - nOut)/2) << "mostly the shortcut";

    // Wrong seeds: a neighbour of the true cell, or a cell a few away
    label nWalk = 0;
    for (label i = 0; i < n; ++i)
    {
        if (expected[i] < 0) continue;
        const label seed = (expected[i] + 1 + i % 3) % mesh.nCells();
        const label found = locator.findCell(p.x()[i], seed);
        ASSERT_EQ(found, expected[i]) << i;
        ++nWalk;
    }
    EXPECT_GT(nWalk, n/2);
}


//- Reference weights of a divided particle: each satellite point's cell
//  by the mesh's search (its own cell when outside), counted
static std::map<label, scalar> satelliteReference
(
    const fvMesh& mesh,
    const List<vector>& offsets,
    const point& x,
    const scalar R,
    const label celli
)
{
    std::map<label, scalar> w;
    for (const vector& o : offsets)
    {
        const label c = mesh.findCell(x + R*o, polyMesh::CELL_TETS);
        w[c < 0 ? celli : c] += 1.0/offsets.size();
    }
    return w;
}


//- Check particle i's divided weights against satelliteReference (1e-15);
//  its number of cells (-1: they differ)
static label checkSatelliteWeights
(
    const fvMesh& mesh,
    const dividedVoidFraction& vf,
    const dem::particleStore& p,
    const label i,
    const label celli
)
{
    const std::map<label, scalar> ref = satelliteReference
    (
        mesh, vf.satelliteOffsets(), p.x()[i], 0.5*p.d()[i], celli
    );
    const SubList<label> cells = vf.particleCells(i);
    const SubList<scalar> w = vf.particleWeights(i);
    EXPECT_EQ(label(ref.size()), cells.size()) << i;
    if (label(ref.size()) != cells.size()) return -1;
    forAll(cells, k)
    {
        EXPECT_EQ(ref.count(cells[k]), 1u) << i;
        if (ref.count(cells[k]) != 1) return -1;
        EXPECT_NEAR(w[k], ref.at(cells[k]), 1e-15) << i;
    }
    return cells.size();
}


// The divided model's shortcuts (the whole sphere inside its cell; the
// cell beyond a face taken without a walk) give the weights of locating
// every satellite point by the mesh's search, on a sheared, graded mesh of
// planar faces (where the plane walk is exact), for particles from a fifth
// of a cell to larger than a cell; the volume is conserved to round-off
TEST(voidFraction, dividedShortcutsEqualSatellites)
{
    testCase c(10, 6, 4, shearedVertices, "3 0.5 2");
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    dividedVoidFraction vf(dictFrom("type divided;"), mesh, locator);

    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(0, 1);
    dem::particleStore p;
    const label n = 4000;
    for (label i = 0; i < n; ++i)
    {
        const scalar y = 0.5*u(gen), z = 0.25*u(gen);
        p.add
        (
            vector(u(gen) + 0.3*y + 0.2*z, y + 0.1*z, z),
            Zero, Zero, 0.01 + 0.12*u(gen), 0, 2500
        );
    }
    locator.locate(p);
    const label nOut = vf.weights(p);
    const label* cell = particleLocator::cellField(p).data();
    label nWhole = 0, nSplit = 0;
    scalar Vp = 0;
    for (label i = 0; i < n; ++i)
    {
        if (cell[i] < 0) continue;
        Vp += constant::mathematical::pi/6*pow3(p.d()[i]);
        const label nCells = checkSatelliteWeights(mesh, vf, p, i, cell[i]);
        ASSERT_GT(nCells, 0) << i;
        ++(nCells == 1 ? nWhole : nSplit);
    }
    EXPECT_GT(nWhole, n/10);
    EXPECT_GT(nSplit, n/10);
    EXPECT_LT(nOut, n/50);

    volScalarField alphaP(makeScalar(mesh, "alphaP"));
    vf.alphaP(alphaP);
    EXPECT_NEAR(gSum(alphaP.primitiveField()*mesh.V().field())/Vp, 1, 1e-12);
}


// The same near the edges and corners of the cells, where the points
// beyond one face are tested against the neighbour's other planes and
// walk on from there (to the cell across an edge or a corner): particles
// around the mesh points and edge midpoints of the sheared, graded mesh
TEST(voidFraction, dividedShortcutsEqualSatellitesAtEdgesAndCorners)
{
    testCase c(10, 6, 4, shearedVertices, "3 0.5 2");
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    dividedVoidFraction vf(dictFrom("type divided;"), mesh, locator);

    std::mt19937 gen(29);
    std::uniform_real_distribution<double> u(0, 1);
    dem::particleStore p;
    const label n = 4000;
    const pointField& pts = mesh.points();
    const edgeList& edges = mesh.edges();
    for (label i = 0; i < n; ++i)
    {
        const point x0 =
            i % 2
          ? pts[label(u(gen)*pts.size()) % pts.size()]
          : edges[label(u(gen)*edges.size()) % edges.size()].centre(pts);
        const vector dx(u(gen) - 0.5, u(gen) - 0.5, u(gen) - 0.5);
        p.add(x0 + 0.03*dx, Zero, Zero, 0.01 + 0.05*u(gen), 0, 2500);
    }
    locator.locate(p);
    vf.weights(p);
    const label* cell = particleLocator::cellField(p).data();
    label nThree = 0, nFour = 0;
    scalar Vp = 0;
    for (label i = 0; i < n; ++i)
    {
        if (cell[i] < 0) continue;
        Vp += constant::mathematical::pi/6*pow3(p.d()[i]);
        const label nCells = checkSatelliteWeights(mesh, vf, p, i, cell[i]);
        ASSERT_GT(nCells, 0) << i;
        nThree += (nCells >= 3);
        nFour += (nCells >= 4);
    }
    // Particles over an edge (three or more cells) and a corner (four or
    // more) are common
    EXPECT_GT(nThree, n/5);
    EXPECT_GT(nFour, n/10);

    volScalarField alphaP(makeScalar(mesh, "alphaP"));
    vf.alphaP(alphaP);
    EXPECT_NEAR(gSum(alphaP.primitiveField()*mesh.V().field())/Vp, 1, 1e-12);
}


// cellPoint with the tetrahedra found once (pyramid of the face first):
// the value of OpenFOAM's interpolationCellPoint in the tetrahedron of the
// full search (polyMeshTetDecomposition::findTet), on a mesh with warped
// faces, for a scalar and a vector field
TEST(particleInterpolation, cellPointTetsAsFullSearchOnDistortedMesh)
{
    testCase c(8, 6, 5);
    fvMesh& mesh = *c.mesh;
    distort(mesh, vector(1.0/8, 0.5/6, 0.25/5), 0.2, 19);
    volScalarField s(makeScalar(mesh, "s"));
    volVectorField U(makeVector(mesh, "U"));
    forAll(mesh.C(), k)
    {
        const point& x = mesh.C()[k];
        s[k] = Foam::sin(7*x.x()) + x.y()*x.z();
        U[k] = vector(x.y(), Foam::cos(5*x.z()), x.x()*x.x());
    }
    s.correctBoundaryConditions();
    U.correctBoundaryConditions();

    std::mt19937 gen(23);
    std::uniform_real_distribution<double> u(0, 1);
    dem::particleStore p;
    const label n = 5000;
    for (label i = 0; i < n; ++i)
    {
        p.add
        (
            vector(u(gen), 0.5*u(gen), 0.25*u(gen)), Zero, Zero, 0.01, 0, 2500
        );
    }
    particleLocator locator(mesh);
    EXPECT_EQ(locator.locate(p), 0);
    const label* cell = particleLocator::cellField(p).data();

    particleInterpolation interp(dictFrom("interpolation cellPoint;"), mesh);
    interpolationCellPoint<scalar> sRef(s);
    interpolationCellPoint<vector> URef(U);
    // Found afresh, then (moved by up to 2 % of a cell) mostly the last
    // tetrahedra again
    std::uniform_real_distribution<double> du(-0.002, 0.002);
    for (label pass = 0; pass < 2; ++pass)
    {
        if (pass == 1)
        {
            const vector L(1, 0.5, 0.25);
            for (label i = 0; i < n; ++i)
            {
                p.x()[i] += vector(du(gen), du(gen), du(gen));
                for (direction c = 0; c < 3; ++c)
                {
                    p.x()[i][c] = min(max(p.x()[i][c], 1e-3), L[c] - 1e-3);
                }
            }
            EXPECT_EQ(locator.locate(p), 0);
        }
        EXPECT_EQ(interp.setPositions(p), 0);
        scalarList sp;
        List<vector> Up;
        interp.interpolate(s, sp);
        interp.interpolate(U, Up);
        for (label i = 0; i < n; ++i)
        {
            const point& x = p.x()[i];
            const tetIndices tet =
                polyMeshTetDecomposition::findTet(mesh, cell[i], x);
            ASSERT_GE(tet.face(), 0) << i;
            const barycentric b = tet.tet(mesh).pointToBarycentric(x);
            EXPECT_NEAR(sp[i], sRef.interpolate(b, tet), 1e-13) << i;
            EXPECT_LT(mag(Up[i] - URef.interpolate(b, tet)), 1e-13) << i;
        }
    }
}


// The locate's depth (particle field cellDepth, the smallest distance of
// the centre from its cell's planes) lets divided skip the planes of a
// particle whose points are all inside: the weights equal, to the bit,
// those of the same particles in the same cells without the field; the
// depth is that of the cell's planes for a walk, 0 after a tree search
TEST(voidFraction, dividedDepthShortcutAsPlanes)
{
    testCase c(10, 6, 4, shearedVertices, "3 0.5 2");
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    dividedVoidFraction vfP(dictFrom("type divided;"), mesh, locator);
    dividedVoidFraction vfQ(dictFrom("type divided;"), mesh, locator);

    std::mt19937 gen(31);
    std::uniform_real_distribution<double> u(0, 1);
    dem::particleStore p;
    const label n = 4000;
    for (label i = 0; i < n; ++i)
    {
        const scalar y = 0.5*u(gen), z = 0.25*u(gen);
        p.add
        (
            vector(u(gen) + 0.3*y + 0.2*z, y + 0.1*z, z),
            Zero, Zero, 0.005 + 0.06*u(gen), 0, 2500
        );
    }
    // The first locate searches the tree (no seeds), the second walks;
    // the depth is kept where the store has the field
    particleLocator::depthField(p);
    locator.locate(p);
    const scalar* depth = particleLocator::depthField(p).data();
    for (label i = 0; i < n; ++i) ASSERT_EQ(depth[i], 0) << i;
    for (label i = 0; i < n; ++i)
    {
        p.x()[i] += 0.004*vector(u(gen) - 0.5, u(gen) - 0.5, u(gen) - 0.5);
    }
    locator.locate(p);
    depth = particleLocator::depthField(p).data();
    const label* cell = particleLocator::cellField(p).data();

    // The same particles in the same cells, without a depth field
    dem::particleStore q;
    for (label i = 0; i < n; ++i)
    {
        q.add(p.x()[i], Zero, Zero, p.d()[i], 0, 2500);
    }
    label* qCell = particleLocator::cellField(q).data();
    for (label i = 0; i < n; ++i) qCell[i] = cell[i];
    // (a locate without the field does not declare it)
    locator.locate(q);
    ASSERT_FALSE(q.findField("cellDepth"));
    for (label i = 0; i < n; ++i) ASSERT_EQ(qCell[i], cell[i]) << i;

    vfP.weights(p);
    vfQ.weights(q);
    label nWalked = 0, nShortcut = 0;
    for (label i = 0; i < n; ++i)
    {
        const SubList<label> cp = vfP.particleCells(i);
        const SubList<label> cq = vfQ.particleCells(i);
        const SubList<scalar> wp = vfP.particleWeights(i);
        const SubList<scalar> wq = vfQ.particleWeights(i);
        ASSERT_EQ(cp.size(), cq.size()) << i;
        forAll(cp, k)
        {
            EXPECT_EQ(cp[k], cq[k]) << i;
            EXPECT_EQ(wp[k], wq[k]) << i;
        }
        if (cell[i] < 0 || depth[i] == 0) continue;
        ++nWalked;
        scalar worst = -GREAT;
        for
        (
            label e = locator.cellStart()[cell[i]];
            e < locator.cellStart()[cell[i] + 1];
            ++e
        )
        {
            worst = max(worst, locator.distance(e, p.x()[i]));
        }
        EXPECT_EQ(depth[i], -worst) << i;
        const scalar reach =
            0.5*p.d()[i]*(std::cbrt(22.0/29.0) + 1e-12) + 1e-15*mag(p.x()[i]);
        if (depth[i] > reach)
        {
            ++nShortcut;
            EXPECT_EQ(cp.size(), 1) << i;
        }
    }
    EXPECT_GT(nWalked, n/2);
    EXPECT_GT(nShortcut, n/10);
    EXPECT_LT(nShortcut, nWalked - n/10);
}


// The vector and scalar spread in one pass give the fields of two spreads
// to the bit
TEST(voidFraction, spreadBothInOnePass)
{
    testCase c(10, 6, 4, shearedVertices, "3 0.5 2");
    const fvMesh& mesh = *c.mesh;
    particleLocator locator(mesh);
    dividedVoidFraction vf(dictFrom("type divided;"), mesh, locator);
    std::mt19937 gen(37);
    std::uniform_real_distribution<double> u(0, 1);
    dem::particleStore p;
    const label n = 3000;
    List<vector> F(n);
    scalarList K(n);
    for (label i = 0; i < n; ++i)
    {
        const scalar y = 0.5*u(gen), z = 0.25*u(gen);
        p.add
        (
            vector(u(gen) + 0.3*y + 0.2*z, y + 0.1*z, z),
            Zero, Zero, 0.01 + 0.1*u(gen), 0, 2500
        );
        F[i] = vector(u(gen) - 0.5, u(gen), -u(gen));
        K[i] = u(gen);
    }
    locator.locate(p);
    vf.weights(p);
    volVectorField f1(makeVector(mesh, "f1")), f2(makeVector(mesh, "f2"));
    volScalarField k1(makeScalar(mesh, "k1")), k2(makeScalar(mesh, "k2"));
    vf.spread(F.cdata(), f1);
    vf.spread(K.cdata(), k1);
    vf.spread(F.cdata(), f2, K.cdata(), k2);
    label nNonZero = 0;
    forAll(f1, k)
    {
        EXPECT_EQ(f1[k], f2[k]) << k;
        EXPECT_EQ(k1[k], k2[k]) << k;
        nNonZero += (k1[k] > 0);
    }
    EXPECT_GT(nNonZero, mesh.nCells()/2);
}


// Cost for 1e5 particles (printed, not tested): CPU time (std::clock, the
// machine is shared) of the seeded locate, each model's weights, alphaP
// and a vector spread, and the interpolations (the positions' cells and
// tetrahedra once, then per field), on 8000 cells about 4.5
// particle diameters wide, the particles moved by up to 0.5 mm since the
// last locate
TEST(voidFraction, cost1e5)
{
    testCase c(40, 20, 10);
    const fvMesh& mesh = *c.mesh;
    dem::particleStore p;
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0.01, 0.99);
    const label n = 100000;
    for (label i = 0; i < n; ++i)
    {
        const vector x(u(gen), 0.5*u(gen), 0.25*u(gen));
        p.add(x, Zero, Zero, 5e-3 + 1e-3*u(gen), 0, 2500);
    }
    particleLocator locator(mesh);
    locator.locate(p);
    for (label i = 0; i < n; ++i)
    {
        p.x()[i] += 1e-3*vector(u(gen) - 0.5, u(gen) - 0.5, u(gen) - 0.5);
    }
    const auto cpuMs = [](const std::clock_t t0)
    {
        return 1e3*double(std::clock() - t0)/CLOCKS_PER_SEC;
    };
    std::clock_t t0 = std::clock();
    const label nOut = locator.locate(p);
    const double tLocate = cpuMs(t0);
    std::printf
    (
        "[ cost     ] %ld particles (%ld outside), %ld cells:"
        " locate seeded %.1f ms\n",
        long(n), long(nOut), long(mesh.nCells()), tLocate
    );

    List<vector> F(n, vector(1, 2, 3));
    volScalarField alphaP(makeScalar(mesh, "alphaP"));
    volVectorField f(makeVector(mesh, "f"));
    for (const word type : {"centre", "divided", "kernel"})
    {
        autoPtr<voidFractionModel> vf = voidFractionModel::New
        (
            dictFrom("type " + type + ";"), mesh, locator
        );
        t0 = std::clock();
        EXPECT_EQ(vf->weights(p), nOut);
        const double tWeights = cpuMs(t0);
        t0 = std::clock();
        vf->alphaP(alphaP);
        vf->spread(F.cdata(), f);
        const double tSpread = cpuMs(t0);
        std::printf
        (
            "[ cost     ] %s: weights %.1f ms (%ld entries),"
            " alphaP + vector spread %.1f ms\n",
            type.c_str(), tWeights,
            long(vf->nEntries()),
            tSpread
        );
    }

    volVectorField U(makeVector(mesh, "U"));
    volScalarField pf(makeScalar(mesh, "p"));
    forAll(mesh.C(), k)
    {
        U[k] = mesh.C()[k];
        pf[k] = mesh.C()[k].x();
    }
    List<vector> Up;
    for (const word scheme : {"cell", "cellPoint"})
    {
        particleInterpolation interp
        (
            dictFrom("interpolation " + scheme + ";"), mesh
        );
        t0 = std::clock();
        EXPECT_EQ(interp.setPositions(p), nOut);
        const double tSet = cpuMs(t0);
        t0 = std::clock();
        EXPECT_EQ(interp.interpolate(U, Up), nOut);
        const double tU = cpuMs(t0);
        t0 = std::clock();
        EXPECT_EQ(interp.interpolateGradient(pf, Up), nOut);
        const double tGrad = cpuMs(t0);
        std::printf
        (
            "[ cost     ] interpolation %s: positions %.1f ms, U %.1f ms,"
            " grad p %.1f ms\n",
            scheme.c_str(), tSet, tU, tGrad
        );
    }
}
