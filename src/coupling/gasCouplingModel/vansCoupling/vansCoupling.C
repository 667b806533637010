#include "vansCoupling.H"
#include "gasParticleForce.H"
#include "uniformDimensionedFields.H"
#include "fvc.H"
#include "mathematicalConstants.H"
#include "demDictRead.H"
#include "PstreamReduceOps.H"

namespace
{
Foam::dragModel::formulation readFormulation(const Foam::dictionary& dict)
{
    return Foam::dragModel::formulationNames.getOrDefault
    (
        "formulation", dict, Foam::dragModel::formulation::A
    );
}

//- The coupling dictionary with only known entries (FatalIOError naming
//- the nearest known one otherwise)
const Foam::dictionary& checked(const Foam::dictionary& dict)
{
    Foam::wordList known
    ({
        "formulation", "drag", "dragModel", "alphaMin", "voidFraction",
        "interpolation"
    });
    for (const char* key : {"drag", "dragModel"})
    {
        Foam::word law;
        if (dict.readIfPresent(key, law)) known.append(law + "Coeffs");
    }
    Foam::dem::checkKeywords(dict, known);
    return dict;
}

//- The voidFraction sub-dictionary, { type centre; } if absent
Foam::dictionary voidFractionDict(const Foam::dictionary& dict)
{
    if (dict.found("voidFraction")) return dict.subDict("voidFraction");
    Foam::dictionary d(dict, Foam::dictionary());
    d.add("type", Foam::word("centre"));
    return d;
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
    drag_(dragModel::New(checked(dict), readFormulation(dict))),
    locator_(mesh),
    voidFraction_
    (
        voidFractionModel::New(voidFractionDict(dict), mesh, locator_)
    ),
    interpolation_(dict, mesh),
    gasU_(cloud.particles().addField<vector>("gasU", "m/s", 0)),
    gasAlpha_(cloud.particles().addField<scalar>("gasAlpha", "", 0, 1)),
    gasGradP_(cloud.particles().addField<vector>("gasGradP", "Pa/m", 0)),
    gasY_(cloud.particles().addField<scalar>("gasY", "", 0, 1)),
    nClipped_(0),
    nOutside_(0),
    floorWarned_(false)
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
    // In parallel every particle first goes to the processor of its cell
    cloud_.migrateNow();
    locator_.locate(p);
    nOutside_ = voidFraction_->weights(p);
    volScalarField solid
    (
        IOobject("alphaP", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimless, Zero)
    );
    voidFraction_->alphaP(solid);
    volScalarField& alpha = gas_.alpha();
    const scalar alphaMin = drag_->alphaMin();
    nClipped_ = 0;
    scalarField& a = alpha.primitiveFieldRef();
    forAll(a, c)
    {
        const scalar gasFraction = 1 - solid[c];
        if (gasFraction < alphaMin) ++nClipped_;
        a[c] = twoWay_ ? max(gasFraction, alphaMin) : 1;
    }
    alpha.correctBoundaryConditions();
    // One-way: the particles' drag sees their own solid fraction
    if (!twoWay_)
    {
        const label* cell = particleLocator::cellField(p).data();
        for (label i = 0; i < p.nOwned(); ++i)
        {
            if (cell[i] >= 0)
            {
                gasAlpha_.values()[i] = max(1 - solid[cell[i]], alphaMin);
            }
        }
    }
}


void Foam::vansCoupling::interpolateToParticles()
{
    dem::particleStore& p = cloud_.particles();
    const label n = p.nOwned();
    const label* cell = particleLocator::cellField(p).data();
    // The interstitial velocity of the superficial fluxes: at a jump of the
    // drag (a bed's edge) the cell-centred U of the pressure-velocity
    // coupling oscillates, the fluxes conserve the flow
    const volVectorField Uflux
    (
        "Uflux",
        vansGas::reconstruct(fvc::interpolate(gas_.alpha())*gas_.phi())
       /gas_.alpha()
    );
    List<vector> v;
    interpolation_.interpolate(Uflux, p, v);
    std::copy(v.begin(), v.end(), gasU_.data());
    interpolation_.interpolateGradient(gas_.p(), p, v);
    const scalar rho = gas_.rho().value();
    for (label i = 0; i < n; ++i) gasGradP_.values()[i] = rho*v[i];
    if (twoWay_)
    {
        List<scalar> a;
        interpolation_.interpolate(gas_.alpha(), p, a);
        std::copy(a.begin(), a.end(), gasAlpha_.data());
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
    List<vector> force(n);
    List<scalar> coeff(n);
    vector gained(Zero);
    for (label i = 0; i < n; ++i)
    {
        force[i] = J[i]/dtFluid;
        coeff[i] = SpTime[i]/dtFluid;
        if (cell[i] >= 0) gained += J[i];
    }
    voidFraction_->spread(force.cdata(), gas_.Fp());
    voidFraction_->spread(coeff.cdata(), gas_.Ksl());
    gas_.Ksl().correctBoundaryConditions();
    gas_.Fp().correctBoundaryConditions();
    reduce(gained, sumOp<vector>());
    const vector lost = gSum(gas_.Fp().primitiveField()*mesh_.V().field())*dtFluid;
    Info<< "    momentum exchange [N s]: particles gained " << gained
        << ", gas lost " << lost << endl;
}


Foam::label Foam::vansCoupling::evolve(const scalar tEnd)
{
    const scalar dtFluid = mesh_.time().deltaTValue();
    // The particles are located and alpha is set for the state at the
    // start of the step: by the constructor, then at the end of each step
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
    reduce(nClipped_, sumOp<label>());
    reduce(nOutside_, sumOp<label>());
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
    // A fluid step is at least one DEM step (the step limit, not the last
    // sub-step): below it the DEM step would be cut below its limit
    const scalar dtDEM = cloud_.stepLimit();
    const scalar newDt = max(min(lambda*dt, maxDeltaT), dtDEM);
    runTime.setDeltaT(newDt, false);
    Info<< "    fluid deltaT " << newDt << " s, DEM step limit " << dtDEM
        << " s" << endl;
    if (lambda*dt < dtDEM && !floorWarned_)
    {
        floorWarned_ = true;
        WarningInFunction
            << "The Courant limit maxCo " << maxCo << " asks for a fluid "
            << "deltaT of " << lambda*dt << " s, below the DEM step limit "
            << dtDEM << " s: deltaT is kept at the DEM step (one DEM step "
            << "per fluid step) and the gas Courant number may exceed maxCo"
            << " (warned once)" << endl;
    }
}
