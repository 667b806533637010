#include "vansCoupling.H"
#include "gasParticleForce.H"
#include "uniformDimensionedFields.H"
#include "fvc.H"
#include "mathematicalConstants.H"
#include "demDictRead.H"
#include "PstreamReduceOps.H"
#include <ctime>

namespace
{
double threadCpu()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}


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
        "interpolation", "dragUpdate"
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

//- dragUpdate: true for fluidStep (K frozen over the fluid step, the
//- default), false for demStep
bool frozenDrag(const Foam::dictionary& dict)
{
    const Foam::word w = dict.getOrDefault<Foam::word>("dragUpdate", "fluidStep");
    if (w != "demStep" && w != "fluidStep")
    {
        FatalIOErrorInFunction(dict)
            << "dragUpdate " << w << " in " << dict.name()
            << ": valid are demStep (the drag coefficient at every DEM step)"
            << " and fluidStep (once per fluid step)" << Foam::exit(Foam::FatalIOError);
    }
    return w == "fluidStep";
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
    gasK_(cloud.particles().addField<scalar>("gasK", "kg/s", 0)),
    nClipped_(0),
    nOutside_(0),
    floorWarned_(false),
    courantWarned_(false),
    force_(nullptr),
    profile_(false)
{
    // The locate keeps each particle's depth in its cell (divided's
    // shortcut for a particle whose sphere is inside its cell)
    particleLocator::depthField(cloud.particles());
    force_ = new gasParticleForce
    (
        drag_(), gas_.rho().value(),
        gas_.rho().value()*gas_.nu().value(), gravity(mesh),
        cloud.particles(), frozenDrag(dict)
    );
    cloud.addForce(autoPtr<dem::particleForce>(force_));
    Info<< "    gas: rho " << gas_.rho().value() << " kg/m^3, nu "
        << gas_.nu().value() << " m^2/s, formulation "
        << dragModel::formulationNames[drag_->form()] << ", drag "
        << drag_->type() << " (coefficient per "
        << (force_->frozen() ? "fluid" : "DEM") << " step), alphaMin "
        << drag_->alphaMin()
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
    const double cpu0 = profile_ ? threadCpu() : 0;
    // In parallel every particle first goes to the processor of its cell
    cloud_.migrateNow();
    locator_.locate(p);
    const double cpu1 = profile_ ? threadCpu() : 0;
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
    if (profile_)
    {
        const double cpu2 = threadCpu();
        cpu_.locate += cpu1 - cpu0;
        cpu_.voidFraction += cpu2 - cpu1;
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
    // Straight into the particle fields
    interpolation_.setPositions(p);
    interpolation_.interpolate(Uflux, gasU_.data());
    vector* gradP = gasGradP_.data();
    interpolation_.interpolateGradient(gas_.p(), gradP);
    const scalar rho = gas_.rho().value();
    for (label i = 0; i < n; ++i) gradP[i] = rho*gradP[i];
    if (twoWay_)
    {
        interpolation_.interpolate(gas_.alpha(), gasAlpha_.data());
    }
    scalarField dSauter(mesh_.nCells());
    UList<scalar> y(gasY_.data(), n);
    const UList<scalar> d(const_cast<scalar*>(p.d()), n);
    dragModel::diameterRatios
    (
        labelUList(const_cast<label*>(cell), n),
        d,
        mesh_.nCells(),
        dSauter,
        y
    );

    // fluidStep: the drag coefficients at the slip of the start of the step
    const double cpu0 = profile_ ? threadCpu() : 0;
    if (force_->frozen())
    {
        scalarList magUr(n);
        const vector* U = p.U();
        for (label i = 0; i < n; ++i)
        {
            magUr[i] = mag(gasU_.values()[i] - U[i]);
        }
        UList<scalar> K(gasK_.data(), n);
        drag_->K
        (
            gas_.rho().value(), gas_.rho().value()*gas_.nu().value(),
            d, UList<scalar>(gasAlpha_.data(), n), magUr, y, K
        );
    }
    force_->freeze(p);
    if (profile_) cpu_.drag += threadCpu() - cpu0;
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
    voidFraction_->spread(force.cdata(), gas_.Fp(), coeff.cdata(), gas_.Ksl());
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
    const double cpu0 = profile_ ? threadCpu() : 0;
    const scalar drag0 = cpu_.drag;
    interpolateToParticles();
    gas_.storeUstar();
    cloud_.resetForceImpulse();
    const double cpu1 = profile_ ? threadCpu() : 0;
    const scalar dragK = cpu_.drag - drag0;
    const scalar force0 = force_->cpuTime();
    // The DEM covers the step to tEnd exactly (clocks kept in step)
    const label nSteps = cloud_.subCycle(tEnd - cloud_.time());
    if (profile_)
    {
        const scalar inDem = force_->cpuTime() - force0;
        cpu_.interpolation += cpu1 - cpu0 - dragK;
        cpu_.dem += threadCpu() - cpu1 - inDem;
        cpu_.drag += inDem;
        ++cpu_.fluidSteps;
        cpu_.demSteps += nSteps;
    }
    updateVoidFraction();
    const double cpu2 = profile_ ? threadCpu() : 0;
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
    const double cpu3 = profile_ ? threadCpu() : 0;
    gas_.solve();
    if (profile_)
    {
        cpu_.exchange += cpu3 - cpu2;
        cpu_.fluid += threadCpu() - cpu3;
    }
    return nSteps;
}


void Foam::vansCoupling::profile(const bool on)
{
    profile_ = on;
    force_->profile(on);
}


void Foam::vansCoupling::resetCpuTime()
{
    cpu_ = cpuTimes();
    force_->resetCpuTime();
}


void Foam::vansCoupling::setDeltaT(Time& runTime) const
{
    const dictionary& cd = runTime.controlDict();
    const scalar Co = gas_.CourantNumber();
    Info<< "    gas Courant number max " << Co << endl;
    if (!cd.getOrDefault<bool>("adjustTimeStep", false))
    {
        if (Co > 1 && !courantWarned_)
        {
            courantWarned_ = true;
            WarningInFunction
                << "The gas Courant number is " << Co << " with a fixed "
                << "deltaT " << runTime.deltaTValue() << " s: the PISO/PIMPLE "
                << "gas solution may diverge above 1. Limit the fluid step "
                << "in " << cd.name() << " (adjustTimeStep yes; maxCo 0.5;)"
                << " or reduce deltaT (warned once)" << endl;
        }
        return;
    }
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
