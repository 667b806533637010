// The gas's face force balance (vansGas): in a steady flow through a fixed
// bed (a jump of alpha and of the implicit coefficient Ksl at both edges)
// the pressure drop over the column is the force the gas exchanged with
// the particles.
#include "vansGas.H"
#include "Time.H"
#include "fvMesh.H"
#include "OSspecific.H"
#include "fvcSurfaceIntegrate.H"
#include <gtest/gtest.h>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

using namespace Foam;

namespace
{

std::string str(const vector& v)
{
    std::ostringstream os;
    os << std::setprecision(17) << '(' << v.x() << ' ' << v.y() << ' '
       << v.z() << ')';
    return os.str();
}

//- A column of n x n x nz cells of 1 mm x 1 mm x dz mm, inlet at its
//  bottom (fixed velocity U0 along the column's axis), outlet at its top
//  (p = 0), slip side walls, air. tilt [rad] rotates the column about the
//  y axis: with dz != 1 the sum n_f S_f of its cells is then not diagonal.
//  pIn > 0: driven by the kinematic pressure pIn at the inlet instead
//  (zero-gradient velocity at both ends, periodic sides, the gas at rest
//  at t = 0)
class columnCase
{
public:

    fileName dir;
    std::unique_ptr<Time> runTime;
    std::unique_ptr<fvMesh> mesh;

    columnCase
    (
        const label nz,
        const scalar U0,
        const label n = 1,
        const scalar tilt = 0,
        const scalar dz = 1,
        const scalar pIn = 0
    )
    {
        const vector axis(std::sin(tilt), 0, std::cos(tilt));
        const vector ex(std::cos(tilt), 0, -std::sin(tilt));
        const vector ey(0, 1, 0);
        const vector Uin(U0*axis);
        const vector top(nz*dz*axis);
        const bool driven = pIn > 0;
        // Driven: periodic sides (a plug flow has no wall)
        const std::string sides
        (
            driven
          ? " front { type cyclic; neighbourPatch back; faces ((0 1 5 4)); }"
            " back { type cyclic; neighbourPatch front; faces ((2 3 7 6)); }"
            " right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }"
            " left { type cyclic; neighbourPatch right; faces ((3 0 4 7)); }"
          : " walls { type wall; faces ((0 1 5 4) (1 2 6 5) (2 3 7 6)"
            " (3 0 4 7)); }"
        );
        const std::string sideU
        (
            driven ? " \"(front|back|left|right)\" { type cyclic; }"
          : " walls { type slip; }"
        );
        const std::string sideP
        (
            driven ? " \"(front|back|left|right)\" { type cyclic; }"
          : " walls { type fixedFluxPressure; }"
        );
        char tmpl[] = "/tmp/vansGasTestXXXXXX";
        dir = mkdtemp(tmpl);
        mkDir(dir/"system");
        mkDir(dir/"constant");
        mkDir(dir/"0");
        const std::string h("FoamFile { version 2.0; format ascii; class ");
        std::ofstream(dir/"system/controlDict")
            << h << "dictionary; object controlDict; }\n"
               "application none; startFrom startTime; startTime 0;"
               " stopAt endTime; endTime 10; deltaT 1e-3;"
               " writeControl timeStep; writeInterval 100000;"
               " writeFormat ascii; writePrecision 17;"
               " writeCompression off; timeFormat general;"
               " timePrecision 6;\n";
        std::ofstream(dir/"system/fvSchemes")
            << h << "dictionary; object fvSchemes; }\n"
               "ddtSchemes { default Euler; }\n"
               "gradSchemes { default Gauss linear; }\n"
               "divSchemes { default none;"
               " div(alphaPhi,U) Gauss limitedLinearV 1;"
               " div((alphaNu*dev2(T(grad(U))))) Gauss linear; }\n"
               "laplacianSchemes { default Gauss linear corrected; }\n"
               "interpolationSchemes { default linear; }\n"
               "snGradSchemes { default corrected; }\n";
        std::ofstream(dir/"system/fvSolution")
            << h << "dictionary; object fvSolution; }\n"
               "solvers {\n"
               " p { solver PCG; preconditioner DIC; tolerance 1e-14;"
               " relTol 0; }\n"
               " pFinal { $p; }\n"
               " \"(U|UFinal)\" { solver PBiCGStab; preconditioner DILU;"
               " tolerance 1e-14; relTol 0; } }\n"
               "PIMPLE { nOuterCorrectors 1; nCorrectors 2;"
               " nNonOrthogonalCorrectors 0; }\n";
        std::ofstream(dir/"system/blockMeshDict")
            << h << "dictionary; object blockMeshDict; }\n"
               "convertToMeters 1e-3;\n"
               "vertices (" << str(vector::zero) << str(n*ex) << str(n*(ex + ey))
            << str(n*ey) << str(top) << str(top + n*ex)
            << str(top + n*(ex + ey)) << str(top + n*ey) << ");\n"
               "blocks (hex (0 1 2 3 4 5 6 7) (" << n << " " << n << " "
            << nz << ")"
               " simpleGrading (1 1 1));\n"
               "boundary ( inlet { type patch; faces ((0 3 2 1)); }"
               " outlet { type patch; faces ((4 5 6 7)); }"
            << sides << " );\n";
        std::ofstream(dir/"constant/transportProperties")
            << h << "dictionary; object transportProperties; }\n"
               "rho [1 -3 0 0 0 0 0] 1.2; nu [0 2 -1 0 0 0 0] 1.5e-5;\n";
        std::ofstream(dir/"0/U")
            << h << "volVectorField; object U; }\n"
               "dimensions [0 1 -1 0 0 0 0]; internalField uniform "
            << str(driven ? vector::zero : Uin) << ";\nboundaryField { inlet { "
            << (driven ? "type zeroGradient;" : "type fixedValue; value uniform "
                + str(Uin) + ";")
            << " } outlet { type zeroGradient; }"
            << sideU << " }\n";
        std::ofstream(dir/"0/p")
            << h << "volScalarField; object p; }\n"
               "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;\n"
               "boundaryField { inlet { "
            << (driven ? "type fixedValue; value uniform " + std::to_string(pIn)
                + ";" : "type fixedFluxPressure;")
            << " } outlet { type fixedValue; value uniform 0; }"
            << sideP << " }\n";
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

    ~columnCase()
    {
        mesh.reset();
        runTime.reset();
        rmDir(dir);
    }
};


//- Steady state of the gas through a fixed bed in cells [k0, k1) at gas
//  fraction alphaBed: the implicit coefficient Ksl = K (1 + (k - k0)/(2
//  (k1 - k0))) and the exchanged force density Fp_z = Ksl U0/alphaBed, the
//  drag on particles at rest of the interstitial velocity of the flux (as
//  vansCoupling gives the particles); returns (inlet p - outlet p) rho
//  [Pa] and the exchanged force per area [Pa]
std::pair<scalar, scalar> steadyBed
(
    const label nz,
    const label k0,
    const label k1,
    const scalar alphaBed,
    const scalar K,
    const scalar U0
)
{
    columnCase c(nz, U0);
    Time& runTime = *c.runTime;
    vansGas gas(*c.mesh, Zero);
    const scalar rho = gas.rho().value();
    const scalar dz = 1e-3;
    for (label k = k0; k < k1; ++k) gas.alpha()[k] = alphaBed;
    gas.alpha().correctBoundaryConditions();
    scalar force = 0;
    for (label step = 0; step < 400; ++step)
    {
        ++runTime;
        gas.storeUstar();
        force = 0;
        for (label k = k0; k < k1; ++k)
        {
            const scalar Kk = K*(1 + 0.5*(k - k0)/(k1 - k0));
            gas.Ksl()[k] = Kk;
            gas.Fp()[k] = vector(0, 0, Kk*U0/alphaBed);
            force += gas.Fp()[k].z()*dz;
        }
        gas.Ksl().correctBoundaryConditions();
        gas.Fp().correctBoundaryConditions();
        gas.solve();
    }
    const label inlet = c.mesh->boundaryMesh().findPatchID("inlet");
    const scalar pIn = gas.p().boundaryField()[inlet][0];
    return {rho*pIn, force};
}

} // End anonymous namespace


TEST(vansGas, pressureDropIsTheExchangedForce)
{
    // 40 cells, a bed in cells 10-29 at alpha 0.4 with Ksl 2e4-3e4
    // kg/(m^3 s) (1/A jumps by a factor 17 and 25 at its edges), 1 cm/s
    // superficial: the momentum flux and viscous terms are below 1e-5 of
    // the drag (measured: 6e-7). With the face value of rAU (Ksl U* - Fp)
    // on the faces instead (the discretisation before 2026-12-15) the
    // pressure drop is 2.2 % below the force.
    const std::pair<scalar, scalar> r = steadyBed(40, 10, 30, 0.4, 2e4, 0.01);
    Info<< "pressure drop " << r.first << " Pa, exchanged force "
        << r.second << " Pa" << endl;
    EXPECT_GT(r.second, 0);
    EXPECT_NEAR(r.first/r.second, 1, 1e-4)
        << "pressure drop " << r.first << " Pa, exchanged force "
        << r.second << " Pa";
}



TEST(vansGas, reconstructIsExactInSkewedCells)
{
    // The flux of a uniform vector in cells whose sum n_f S_f has
    // off-diagonal components (a column of 1 x 1 x 2 mm cells tilted by
    // 30 degrees): the reconstruction returns the vector to round-off in
    // every cell (fvc::reconstruct of OpenFOAM v1912 as compiled here gets
    // the y and z components wrong in such cells)
    columnCase c(6, 0.01, 2, constant::mathematical::pi/6, 2);
    const fvMesh& mesh = *c.mesh;
    const surfaceVectorField SfHat(mesh.Sf()/mesh.magSf());
    const volTensorField T(fvc::surfaceSum(SfHat*mesh.Sf()));
    scalar offDiagonal = 0;
    forAll(T, celli)
    {
        offDiagonal = max(offDiagonal, mag(T[celli].xz())/mag(T[celli]));
    }
    EXPECT_GT(offDiagonal, 0.1) << "sum n_f S_f must not be diagonal";

    const dimensionedVector V("V", dimVelocity, vector(0.3, -0.7, 1.1));
    const surfaceScalarField phi("phi", mesh.Sf() & V);
    const volVectorField r(vansGas::reconstruct(phi));
    scalar err = 0;
    forAll(r, celli)
    {
        err = max(err, mag(r[celli] - V.value())/mag(V.value()));
    }
    EXPECT_LT(err, 1e-12) << "reconstructed flux of a uniform vector";
}


TEST(vansGas, pressureDrivenPlugFlowInSkewedCells)
{
    // A column of 1 x 1 x 2 mm cells tilted by 30 degrees (periodic sides)
    // driven by the kinematic pressure difference dp over its length L:
    // the gas is a plug that accelerates at dp/L along the axis,
    // u = n dt dp/L after n steps (uniform u: no convection or viscous
    // stress; implicit Euler is exact for a constant acceleration). With
    // fvc::reconstruct in the velocity correction and the predictor (before
    // vansGas::reconstruct) the solver diverges here within the 20 steps.
    // Measured with the fix: 1.2e-4 (the pressure-velocity splitting of
    // the first steps from p = 0).
    const label nz = 10;
    const scalar tilt = constant::mathematical::pi/6, h = 2, dp = 0.01;
    columnCase c(nz, 0, 2, tilt, h, dp);
    Time& runTime = *c.runTime;
    vansGas gas(*c.mesh, Zero);
    const vector axis(std::sin(tilt), 0, std::cos(tilt));
    const scalar L = 1e-3*nz*h;
    const label nSteps = 20;
    for (label step = 0; step < nSteps; ++step)
    {
        ++runTime;
        gas.storeUstar();
        gas.solve();
    }
    const vector exact(nSteps*runTime.deltaTValue()*dp/L*axis);
    scalar err = 0;
    forAll(gas.U(), celli)
    {
        err = max(err, mag(gas.U()[celli] - exact)/mag(exact));
    }
    Info<< "plug flow: u " << gas.U()[0] << ", exact " << exact
        << ", max relative error " << err << endl;
    EXPECT_LT(err, 1e-3) << "plug velocity after " << nSteps << " steps";
}
