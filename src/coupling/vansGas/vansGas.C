#include "vansGas.H"
#include "IOdictionary.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "adjustPhi.H"
#include "findRefCell.H"
#include "zeroGradientFvPatchFields.H"
#include "extrapolatedCalculatedFvPatchFields.H"

namespace
{
Foam::IOdictionary transportDict(const Foam::fvMesh& mesh)
{
    return Foam::IOdictionary
    (
        Foam::IOobject
        (
            "transportProperties", mesh.time().constant(), mesh,
            Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE
        )
    );
}

Foam::dimensionedScalar readPositive
(
    const Foam::dictionary& dict,
    const Foam::word& name,
    const Foam::dimensionSet& dims
)
{
    Foam::dimensionedScalar v(name, dims, dict);
    if (!(v.value() > 0) || v.value() > 1e30)
    {
        FatalIOErrorInFunction(dict)
            << "Gas property '" << name << "' = " << v.value()
            << " must be positive and finite" << Foam::exit(Foam::FatalIOError);
    }
    return v;
}
}


Foam::vansGas::vansGas(const fvMesh& mesh, const vector& g)
:
    mesh_(mesh),
    rho_(readPositive(transportDict(mesh), "rho", dimDensity)),
    nu_(readPositive(transportDict(mesh), "nu", dimViscosity)),
    g_("g", dimAcceleration, g),
    pimple_(const_cast<fvMesh&>(mesh)),
    U_
    (
        IOobject
        (
            "U", mesh.time().timeName(), mesh,
            IOobject::MUST_READ, IOobject::AUTO_WRITE
        ),
        mesh
    ),
    p_
    (
        IOobject
        (
            "p", mesh.time().timeName(), mesh,
            IOobject::MUST_READ, IOobject::AUTO_WRITE
        ),
        mesh
    ),
    phi_
    (
        IOobject
        (
            "phi", mesh.time().timeName(), mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        fvc::flux(U_)
    ),
    alpha_
    (
        IOobject
        (
            "alpha", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    ),
    alphaPhi_
    (
        IOobject
        (
            "alphaPhi0", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE
        ),
        fvc::interpolate(alpha_)*phi_
    ),
    Ksl_
    (
        IOobject
        (
            "Ksl", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimDensity/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    Fp_
    (
        IOobject
        (
            "Fp", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    Ustar_("Ustar", U_),
    pRefCell_(0),
    pRefValue_(0),
    cumulativeContErr_(0)
{
    if (U_.dimensions() != dimVelocity)
    {
        FatalErrorInFunction
            << U_.objectPath() << " must be a velocity [m/s]" << exit(FatalError);
    }
    if (p_.dimensions() != dimPressure/dimDensity)
    {
        FatalErrorInFunction
            << p_.objectPath() << " must be the kinematic pressure [m^2/s^2]"
            << " (dimensions [0 2 -2 0 0 0 0])" << exit(FatalError);
    }
    alpha_.oldTime();
    alphaPhi_.oldTime();
    setRefCell(p_, pimple_.dict(), pRefCell_, pRefValue_);
    mesh_.setFluxRequired(p_.name());
}


// fvc::reconstruct(phi) of OpenFOAM v1912 is inv(T) & tmp(b): the product
// reuses b's storage for its result, while the field loops declare result
// and operands __restrict__. As compiled here (GCC 12, -O3) the result
// vector is built in place: its y and z components are computed from the
// already overwritten x. Exact where T is diagonal (axis-aligned hexahedra,
// every blockMesh box), wrong by orders of magnitude in snapped and
// tetrahedral cells. Here T, its inverse and b are separate fields.
Foam::tmp<Foam::volVectorField> Foam::vansGas::reconstruct
(
    const surfaceScalarField& phi
)
{
    const fvMesh& mesh = phi.mesh();
    const surfaceVectorField SfHat(mesh.Sf()/mesh.magSf());
    const volTensorField T(fvc::surfaceSum(SfHat*mesh.Sf()));
    const volVectorField b(fvc::surfaceSum(SfHat*phi));
    const tensorField invT(inv(T.primitiveField()));

    tmp<volVectorField> tresult
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + phi.name() + ')', phi.instance(), mesh,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            mesh,
            dimensionedVector(phi.dimensions()/dimArea, Zero),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    vectorField& result = tresult.ref().primitiveFieldRef();
    forAll(result, celli)
    {
        result[celli] = invT[celli] & b[celli];
    }
    tresult.ref().correctBoundaryConditions();
    return tresult;
}


Foam::scalar Foam::vansGas::CourantNumber() const
{
    const scalarField sumPhi(fvc::surfaceSum(mag(phi_))().primitiveField());
    return 0.5*gMax(sumPhi/mesh_.V().field())*mesh_.time().deltaTValue();
}


void Foam::vansGas::solve()
{
    volVectorField& U = U_;
    volScalarField& p = p_;
    surfaceScalarField& phi = phi_;
    const volScalarField& alpha = alpha_;
    const surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
    const surfaceScalarField alphaPhi("alphaPhi", alphaf*phi);
    const volScalarField alphaNu("alphaNu", alpha*nu_);

    // Exchange: -Ksl/rho (U - U*) - Fp/rho. Ksl U is implicit in A and
    // Ksl U* goes with it into H, so that at U = U* the two cancel on the
    // faces as in the cells; Fp and gravity act on the faces as the
    // pressure gradient does (rAUf times the face value): in a steady bed
    // the face pressure gradient is then the face value of the force, and
    // the pressure drop over a column is the force the gas exchanged.
    // (rAU*Fp interpolated instead loses the drag of the half cells at a
    // jump of Ksl, a bed's edge: there rAU jumps by an order of magnitude.)
    const volScalarField KbyRho("KbyRho", Ksl_/rho_);
    const volVectorField KUstar("KUstar", KbyRho*Ustar_);
    const surfaceScalarField FpbyRhof
    (
        "FpbyRhof",
        fvc::interpolate(Fp_/rho_) & mesh_.Sf()
    );

    while (pimple_.loop())
    {
        fvVectorMatrix UEqn
        (
            fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
          - fvm::Sp(fvc::ddt(alpha) + fvc::div(alphaPhi), U)
          - fvm::laplacian(alphaNu, U)
          - fvc::div(alphaNu*dev2(T(fvc::grad(U))))
          + fvm::Sp(KbyRho, U)
        );
        UEqn.relax();

        const volScalarField rAU(1.0/UEqn.A());
        const surfaceScalarField rAUf("Dp", fvc::interpolate(rAU));
        const surfaceScalarField phiForces
        (
            rAUf*(alphaf*(g_ & mesh_.Sf()) - FpbyRhof)
        );

        if (pimple_.momentumPredictor())
        {
            Foam::solve
            (
                UEqn
             ==
                KUstar
              + reconstruct(phiForces/rAUf - fvc::snGrad(p)*mesh_.magSf())
            );
        }

        while (pimple_.correct())
        {
            const volVectorField HbyA
            (
                constrainHbyA(rAU*(UEqn.H() + KUstar), U, p)
            );
            // The face value of alpha HbyA, the superficial velocity: in a
            // steady flow through a jump of alpha (a bed's edge) the
            // superficial flux is continuous and the interstitial velocity
            // is not, so that its linear face value would differ from the
            // flux and add a spurious pressure jump. The ddtCorr likewise.
            surfaceScalarField phiHbyA
            (
                "phiHbyA",
                (
                    fvc::flux(alpha*HbyA)
                  + rAUf*fvc::ddtCorr(alpha, U, alphaPhi_)
                )/alphaf
            );
            if (p.needReference())
            {
                adjustPhi(phiHbyA, U, p);
            }
            phiHbyA += phiForces;
            constrainPressure(p, U, phiHbyA, rAUf);

            while (pimple_.correctNonOrthogonal())
            {
                fvScalarMatrix pEqn
                (
                    fvm::laplacian(alphaf*rAUf, p)
                 ==
                    fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
                );
                pEqn.setReference(pRefCell_, pRefValue_);
                pEqn.solve(mesh_.solver(p.select(pimple_.finalInnerIter())));

                if (pimple_.finalNonOrthogonalIter())
                {
                    phi = phiHbyA - pEqn.flux()/alphaf;
                    p.relax();
                    U = HbyA
                      + rAU*reconstruct((phiForces - pEqn.flux()/alphaf)/rAUf);
                    U.correctBoundaryConditions();
                }
            }
        }
    }

    alphaPhi_ = alphaf*phi;

    // Continuity error of the gas: ddt(alpha) + div(alpha phi)
    const volScalarField contErr(fvc::ddt(alpha) + fvc::div(alphaf*phi));
    const scalar dt = mesh_.time().deltaTValue();
    const scalar sumLocal =
        dt*gSum(mag(contErr.primitiveField())*mesh_.V().field())
       /gSum(mesh_.V().field());
    const scalar global =
        dt*gSum(contErr.primitiveField()*mesh_.V().field())
       /gSum(mesh_.V().field());
    cumulativeContErr_ += global;
    Info<< "    gas continuity errors: sum local = " << sumLocal
        << ", global = " << global << ", cumulative = " << cumulativeContErr_
        << endl;
}
