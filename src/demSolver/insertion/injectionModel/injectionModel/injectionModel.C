#include "DynamicList.H"
#include <sstream>
#include "injectionModel.H"
#include "demCloud.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(injectionModel, 0);
    defineRunTimeSelectionTable(injectionModel, dictionary);
}
}


Foam::dem::injectionModel::injectionModel
(
    const word& name,
    const dictionary& dict,
    const std::shared_ptr<massLedger>& ledger
)
:
    cloudFunction(name),
    dict_(dict),
    ledger_(ledger),
    gen_()
{
    const label seed = dict.getOrDefault<label>("seed", 0);
    if (seed < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'seed' = " << seed << " must be >= 0"
            << exit(FatalIOError);
    }
    gen_.seed(std::uint64_t(seed));
    if (!ledger_)
    {
        FatalErrorInFunction
            << "Injection " << name << ": no mass ledger" << abort(FatalError);
    }
}


Foam::label Foam::dem::injectionModel::phaseIndex
(
    const demCloud& cloud,
    const word& name,
    const dictionary& context
)
{
    const materialTable& mat = cloud.materials();
    for (label ph = 0; ph < mat.nPhases(); ++ph)
    {
        if (mat.name(ph) == name) return ph;
    }
    wordList phases(mat.nPhases());
    for (label ph = 0; ph < mat.nPhases(); ++ph) phases[ph] = mat.name(ph);
    FatalIOErrorInFunction(context)
        << "Unknown phase '" << name << "' in 'phases'" << nl
        << "Solid phases: " << phases << exit(FatalIOError);
    return -1;
}


Foam::autoPtr<Foam::psdModel> Foam::dem::injectionModel::phasePsd
(
    const demCloud& cloud,
    const label phase,
    const dictionary& phaseDict
)
{
    if (phaseDict.found("sizeDistribution"))
    {
        return psdModel::New(phaseDict.subDict("sizeDistribution"));
    }
    const dictionary& md = cloud.materials().materialDict(phase);
    if (!md.found("sizeDistribution"))
    {
        FatalIOErrorInFunction(phaseDict)
            << "Phase " << cloud.materials().name(phase) << " has no "
            << "'sizeDistribution', neither here nor in its material entry"
            << exit(FatalIOError);
    }
    return psdModel::New(md.subDict("sizeDistribution"));
}


void Foam::dem::injectionModel::reportSizes
(
    const word& phaseName,
    const psdModel& psd,
    const std::vector<scalar>& sampled
) const
{
    scalar s1 = 0, s3 = 0, s4 = 0;
    for (const scalar d : sampled)
    {
        s1 += d; s3 += d*d*d; s4 += d*d*d*d;
    }
    const scalar n = max(scalar(sampled.size()), 1.0);
    const scalar mean = s1/n;
    scalar var = 0;
    for (const scalar d : sampled) var += sqr(d - mean);
    const scalar sd = Foam::sqrt(var/n);
    Info<< "injection " << name() << ", phase " << phaseName << ":" << nl
        << "    requested: number-mean " << psd.numberMean()
        << " m, mass-mean " << psd.massMean()
        << " m, std " << psd.numberStdDev() << " m" << nl
        << "    sampled (" << sampled.size() << "): number-mean " << mean
        << " m, mass-mean " << (s3 > 0 ? s4/s3 : 0)
        << " m, std " << sd << " m" << endl;
}


void Foam::dem::injectionModel::insert
(
    const vector& x,
    const vector& U,
    const scalar d,
    const label phase
)
{
    newX_.append(x);
    newU_.append(U);
    newD_.append(d);
    newPhase_.append(phase);
}


void Foam::dem::injectionModel::commit(demCloud& cloud)
{
    const labelList index(cloud.addParticles(newX_, newU_, newD_, newPhase_));
    for (const label i : index)
    {
        if (i >= 0)
        {
            ledger_->inserted(cloud.particles().phase()[i], cloud.particles().m()[i]);
        }
    }
    newX_.clear();
    newU_.clear();
    newD_.clear();
    newPhase_.clear();
}


Foam::scalar Foam::dem::injectionModel::sphereMass
(
    const demCloud& cloud,
    const label phase,
    const scalar d
)
{
    return particleStore::massOf(cloud.materials().density(phase), d);
}


void Foam::dem::injectionModel::writeState(dictionary& dict) const
{
    // One string per word of the state: dictionary strings are short
    std::ostringstream os;
    os << gen_;
    std::istringstream is(os.str());
    DynamicList<string> words;
    for (std::string w; is >> w; )
    {
        words.append(w);
    }
    dict.add("generator", List<string>(words));
}


void Foam::dem::injectionModel::readState(const dictionary& dict)
{
    const List<string> words(dict.get<List<string>>("generator"));
    std::string all;
    for (const string& w : words)
    {
        all += w + ' ';
    }
    std::istringstream is(all);
    is >> gen_;
    if (is.fail())
    {
        FatalIOErrorInFunction(dict)
            << "Bad generator state for injection " << name()
            << exit(FatalIOError);
    }
}
