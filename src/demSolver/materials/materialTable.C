#include "materialTable.H"
#include "contactLaw.H"
#include "demDictRead.H"

void Foam::dem::materialTable::readMaterial
(
    const word& name,
    const dictionary& d,
    bool isPhase
)
{
    static const wordList wallKeys
    ({
        "kn", "kt", "ktRatio", "restitution", "friction", "rollingFriction",
        "youngsModulus", "poissonsRatio"
    });
    static const wordList phaseKeys
    ({
        "density", "sizeDistribution", "kn", "kt", "ktRatio", "restitution",
        "friction", "rollingFriction", "youngsModulus", "poissonsRatio"
    });
    checkKeywords(d, isPhase ? phaseKeys : wallKeys);
    names_.append(name);
    // Plausible ranges (checked here so that every law sees valid entries):
    // no solid is denser than 1e5 kg/m^3 or stiffer than 1e13 Pa, no
    // linear spring above 1e12 N/m (a very soft one is caught by the time
    // step: dpmHopperFoam checks the DEM step against deltaT)
    density_.push_back
    (
        isPhase ? readScalarInRange(d, "density", 1e-3, 1e5) : 0
    );
    readScalarInRange(d, "restitution", 0, 1, true);
    readScalarInRange(d, "friction", 0, 10);
    readScalarInRangeOrDefault(d, "rollingFriction", 0, 0, 10);
    readScalarInRangeOrDefault(d, "kn", 1, 0, 1e12, true);
    readScalarInRangeOrDefault(d, "kt", 1, 0, 1e12, true);
    readScalarInRangeOrDefault(d, "ktRatio", 1, 1e-3, 10);
    readScalarInRangeOrDefault(d, "youngsModulus", 1, 1e3, 1e13);
    dicts_.append(new dictionary(d));
}


Foam::dem::pairCoeffs
Foam::dem::materialTable::mix(const label a, const label b) const
{
    const dictionary& da = dicts_[a];
    const dictionary& db = dicts_[b];
    auto harmonic = [](scalar x, scalar y)
    {
        return (x + y > 0) ? 2*x*y/(x + y) : 0;
    };
    auto get = [](const dictionary& d, const word& k, scalar deflt)
    {
        return readScalarInRangeOrDefault(d, k, deflt, 0, unbounded);
    };

    pairCoeffs c;
    c.e = std::sqrt(da.get<scalar>("restitution")*db.get<scalar>("restitution"));
    c.mu = 0.5*(da.get<scalar>("friction") + db.get<scalar>("friction"));
    c.muR = 0.5*(get(da, "rollingFriction", 0) + get(db, "rollingFriction", 0));

    const scalar kna = get(da, "kn", 0), knb = get(db, "kn", 0);
    c.kn = harmonic(kna, knb);
    const scalar rA = get(da, "ktRatio", 2.0/7.0);
    const scalar rB = get(db, "ktRatio", 2.0/7.0);
    c.kt = harmonic(get(da, "kt", rA*kna), get(db, "kt", rB*knb));

    const scalar Ea = get(da, "youngsModulus", 0);
    const scalar Eb = get(db, "youngsModulus", 0);
    if (Ea > 0 && Eb > 0)
    {
        const scalar na = readScalarInRange(da, "poissonsRatio", -1, 0.5, true, true);
        const scalar nb = readScalarInRange(db, "poissonsRatio", -1, 0.5, true, true);
        c.Estar = 1/((1 - na*na)/Ea + (1 - nb*nb)/Eb);
        c.Gstar = 1/(2*(2 - na)*(1 + na)/Ea + 2*(2 - nb)*(1 + nb)/Eb);
    }
    return c;
}


void Foam::dem::materialTable::applyOverride
(
    pairCoeffs& c,
    const dictionary& d
) const
{
    static const wordList allowed
    ({
        "kn", "kt", "restitution", "friction", "rollingFriction",
        "effectiveYoungsModulus", "effectiveShearModulus"
    });
    for (const entry& e : d)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(d)
                << "Unknown pair entry '" << e.keyword() << "'; allowed: "
                << allowed << exit(FatalIOError);
        }
    }
    const scalar kn0 = c.kn;
    c.kn = readScalarInRangeOrDefault(d, "kn", c.kn, 0, unbounded, true);
    // A new kn without kt keeps the pair's kt/kn ratio
    if (kn0 > 0 && !d.found("kt")) c.kt *= c.kn/kn0;
    c.kt = readScalarInRangeOrDefault(d, "kt", c.kt, 0, unbounded, true);
    c.e = readScalarInRangeOrDefault(d, "restitution", c.e, 0, 1, true);
    c.mu = readScalarInRangeOrDefault(d, "friction", c.mu, 0, unbounded);
    c.muR =
        readScalarInRangeOrDefault(d, "rollingFriction", c.muR, 0, unbounded);
    c.Estar = readScalarInRangeOrDefault
    (
        d, "effectiveYoungsModulus", c.Estar, 0, unbounded, true
    );
    c.Gstar = readScalarInRangeOrDefault
    (
        d, "effectiveShearModulus", c.Gstar, 0, unbounded, true
    );
}


Foam::dem::materialTable::materialTable
(
    const dictionary& dict,
    const contactLaw& law
)
:
    nPhases_(0)
{
    const dictionary& phases = dict.subDict("phases");
    for (const entry& e : phases)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(phases)
                << "Entry '" << e.keyword() << "' is not a phase dictionary"
                << exit(FatalIOError);
        }
        readMaterial(e.keyword(), e.dict(), true);
    }
    nPhases_ = names_.size();
    if (nPhases_ == 0)
    {
        FatalIOErrorInFunction(phases)
            << "No solid phases defined" << exit(FatalIOError);
    }
    if (dict.found("wallMaterials"))
    {
        const dictionary& walls = dict.subDict("wallMaterials");
        for (const entry& e : walls)
        {
            if (!e.isDict() || names_.found(e.keyword()))
            {
                FatalIOErrorInFunction(walls)
                    << "Wall material '" << e.keyword()
                    << "' is not a dictionary or repeats a phase name"
                    << exit(FatalIOError);
            }
            readMaterial(e.keyword(), e.dict(), false);
        }
    }

    const label n = names_.size();
    pairs_.resize(n*n);
    for (label a = 0; a < n; ++a)
    {
        for (label b = 0; b < n; ++b)
        {
            pairs_[a*n + b] = mix(a, b);
        }
    }

    if (dict.found("interactions"))
    {
        const dictionary& inter = dict.subDict("interactions");
        for (const entry& e : inter)
        {
            const word& key = e.keyword();
            const auto dash = key.find('-');
            if (!e.isDict() || dash == std::string::npos)
            {
                FatalIOErrorInFunction(inter)
                    << "Interaction '" << key << "' must be a dictionary "
                    << "named <material>-<material>" << exit(FatalIOError);
            }
            const label a = index(key.substr(0, dash), inter);
            const label b = index(key.substr(dash + 1), inter);
            applyOverride(pairs_[a*n + b], e.dict());
            pairs_[b*n + a] = pairs_[a*n + b];
        }
    }

    for (label a = 0; a < n; ++a)
    {
        for (label b = 0; b < n; ++b)
        {
            law.prepare(pairs_[a*n + b], dicts_[a], dicts_[b]);
        }
    }
}


Foam::label Foam::dem::materialTable::index
(
    const word& name,
    const dictionary& context
) const
{
    const label i = names_.find(name);
    if (i < 0)
    {
        FatalIOErrorInFunction(context)
            << "Unknown material '" << name << "'; known: " << names_
            << exit(FatalIOError);
    }
    return i;
}
