#include "vansCoupling.H"
#include "gasParticleForce.H"
#include "uniformDimensionedFields.H"
#include "fvc.H"
#include "mathematicalConstants.H"

namespace
{
Foam::dragModel::formulation readFormulation(const Foam::dictionary& dict)
{
    return Foam::dragModel::formulationNames.getOrDefault
    (
        "formulation", dict, Foam::dragModel::formulation::A
    );
}

Foam::vector gravity(const Foam::fvMesh& mesh)
{
    return Foam::uniformDimensionedVectorField
    (
        Foam::IOobject
        (
            "g", mesh.time().constant(), mesh,
            Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE, false
        )
    ).value();
}
}


Foam::vansCoupling::vansCoupling
(
    const dictionary& dict,
    const fvMesh& mesh,
    dem::demCloud& cloud,
    const bool twoWay
)
:
    gasCouplingModel(mesh, cloud),
    twoWay_(twoWay),
    gas_(mesh, gravity(mesh)),
    drag_(dragModel::New(dict, readFormulation(dict))),
    locator_(mesh),
    gasU_(cloud.particles().addField<vector>("gasU", "m/s", 0)),
    gasAlpha_(cloud.particles().addField<scalar>("gasAlpha", "", 0, 1)),
    gasGradP_(cloud.particles().addField<vector>("gasGradP", "Pa/m", 0)),
    gasY_(cloud.particles().addField<scalar>("gasY", "", 0, 1)),
    nClipped_(0),
    nOutside_(0)
{
    cloud.addForce
    (
        autoPtr<dem::particleForce>
        (
            new gasParticleForce
            (
                drag_(), gas_.rho().value(),
                gas_.rho().value()*gas_.nu().value(), gravity(mesh),
                cloud.particles()
            )
        )
    );
    Info<< "    gas: rho " << gas_.rho().value() << " kg/m^3, nu "
        << gas_.nu().value() << " m^2/s, formulation "
        << dragModel::formulationNames[drag_->form()] << ", drag "
        << drag_->type() << ", alphaMin " << drag_->alphaMin()
        << (twoWay ? "" : "; one-way: the gas does not feel the particles")
        << endl;
    // The gas fraction of the particles present at the start (an initial
    // packing, a restart) is the old-time value of the first step's
    // ddt(alpha): the gas is not pushed out by particles already there
    updateVoidFraction();
}


void Foam::vansCoupling::updateVoidFraction()
{
    dem::particleStore& p = cloud_.particles();
    nOutside_ = locator_.locate(p);
    const label* cell = particleLocator::cellField(p).data();
    scalarField solid(mesh_.nCells(), Zero);
    const scalar pi = constant::mathematical::pi;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (cell[i] >= 0) solid[cell[i]] += pi*pow3(p.d()[i])/6.0;
    }
    solid /= mesh_.V().field();
    volScalarField& alpha = gas_.alpha();
    const scalar alphaMin = drag_->alphaMin();
    nClipped_ = 0;
    scalarField& a = alpha.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = twoWay_ ? 1 - solid[c] : 1;
        if (1 - solid[c] < alphaMin)
        {
            ++nClipped_;
            if (twoWay_) a[c] = alphaMin;
        }
    }
    alpha.correctBoundaryConditions();
    // The particles' own gas fraction (one-way: not the gas's)
    if (!twoWay_)
    {
        for (label i = 0; i < p.nOwned(); ++i)
        {
            if (cell[i] >= 0) gasAlpha_.values()[i] = max(1 - solid[cell[i]], alphaMin);
        }
    }
}


void Foam::vansCoupling::interpolateToParticles()
{
    dem::particleStore& p = cloud_.particles();
    const label n = p.nOwned();
    const label* cell = particleLocator::cellField(p).data();
    const volVectorField gradP(gas_.rho()*fvc::grad(gas_.p()));
    // The interstitial velocity of the superficial fluxes: at a jump of the
    // drag (a bed's edge) the cell-centred U of the pressure-velocity
    // coupling is off by tens of per cent, the fluxes conserve the flow
    const volVectorField Uflux
    (
        fvc::reconstruct(fvc::interpolate(gas_.alpha())*gas_.phi())
       /gas_.alpha()
    );
    const vectorField& U = Uflux.primitiveField();
    const scalarField& alpha = gas_.alpha().primitiveField();
    for (label i = 0; i < n; ++i)
    {
        const label c = cell[i];
        if (c < 0) continue;
        gasU_.values()[i] = U[c];
        gasGradP_.values()[i] = gradP[c];
        if (twoWay_) gasAlpha_.values()[i] = alpha[c];
    }
    scalarField dSauter(mesh_.nCells());
    UList<scalar> y(gasY_.data(), n);
    dragModel::diameterRatios
    (
        labelUList(const_cast<label*>(cell), n),
        UList<scalar>(const_cast<scalar*>(p.d()), n),
        mesh_.nCells(),
        dSauter,
        y
    );
}


void Foam::vansCoupling::exchangeMomentum(const scalar dtFluid)
{
    dem::particleStore& p = cloud_.particles();
    const label n = p.nOwned();
    const label* cell = particleLocator::cellField(p).data();
    const vector* J = p.field<vector>("forceImpulse").data();
    const scalar* SpTime = p.field<scalar>("forceSpTime").data();
    volScalarField& Ksl = gas_.Ksl();
    volVectorField& Fp = gas_.Fp();
    scalarField& K = Ksl.primitiveFieldRef();
    vectorField& F = Fp.primitiveFieldRef();
    K = Zero;
    F = Zero;
    vector gained(Zero);
    for (label i = 0; i < n; ++i)
    {
        const label c = cell[i];
        if (c < 0) continue;
        gained += J[i];
        K[c] += SpTime[i]/dtFluid;
        F[c] += J[i]/dtFluid;
    }
    K /= mesh_.V().field();
    F /= mesh_.V().field();
    Ksl.correctBoundaryConditions();
    Fp.correctBoundaryConditions();
    const vector lost = gSum(F*mesh_.V().field())*dtFluid;
    Info<< "    momentum exchange [N s]: particles gained " << gained
        << ", gas lost " << lost << endl;
}


Foam::label Foam::vansCoupling::evolve(const scalar tEnd)
{
    const scalar dtFluid = mesh_.time().deltaTValue();
    updateVoidFraction();
    interpolateToParticles();
    gas_.storeUstar();
    cloud_.resetForceImpulse();
    // The DEM covers the step to tEnd exactly (clocks kept in step)
    const label nSteps = cloud_.subCycle(tEnd - cloud_.time());
    updateVoidFraction();
    if (twoWay_)
    {
        exchangeMomentum(dtFluid);
    }
    if (nClipped_ || nOutside_)
    {
        Info<< "    " << nClipped_ << " cells with the gas fraction clipped at "
            << drag_->alphaMin() << ", " << nOutside_
            << " particles outside the mesh" << endl;
    }
    gas_.solve();
    return nSteps;
}


void Foam::vansCoupling::setDeltaT(Time& runTime) const
{
    const dictionary& cd = runTime.controlDict();
    const scalar Co = gas_.CourantNumber();
    Info<< "    gas Courant number max " << Co << endl;
    if (!cd.getOrDefault<bool>("adjustTimeStep", false)) return;
    const scalar maxCo = cd.get<scalar>("maxCo");
    if (!(maxCo > 0))
    {
        FatalIOErrorInFunction(cd)
            << "maxCo must be positive" << exit(FatalIOError);
    }
    const scalar maxDeltaT = cd.getOrDefault<scalar>("maxDeltaT", GREAT);
    const scalar dt = runTime.deltaTValue();
    const scalar factor = maxCo/(Co + SMALL);
    const scalar lambda = min(min(factor, 1 + 0.1*factor), 1.2);
    // At least one DEM step per fluid step
    const scalar newDt = max(min(lambda*dt, maxDeltaT), cloud_.deltaT());
    runTime.setDeltaT(newDt, false);
    Info<< "    fluid deltaT " << newDt << " s, DEM step " << cloud_.deltaT()
        << " s" << endl;
}
