#include "bedMonitor.H"
#include "demCloud.H"
#include "demDictRead.H"
#include "OSspecific.H"
#include "byteExchange.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include <numeric>

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(bedMonitor, 0);
    addToRunTimeSelectionTable(monitorModel, bedMonitor, dictionary);
}
}


Foam::dem::bedMonitor::bedMonitor
(
    const word& name,
    const dictionary& dict,
    const demCloud& cloud,
    const fileName& outputDir,
    const std::shared_ptr<massLedger>& ledger
)
:
    monitorModel(name, outputDir, ledger),
    origin_(dict.getOrDefault<vector>("origin", Zero)),
    direction_(dict.getOrDefault<vector>("direction", vector(0, 0, 1))),
    fraction_
    (
        readScalarInRangeOrDefault(dict, "fraction", 0.95, 0, 1, true, false)
    ),
    writeInterval_
    (
        readScalarInRangeOrDefault(dict, "writeInterval", 0.01, 0, unbounded)
    ),
    lastWrite_(-unbounded)
{
    const scalar len = mag(direction_);
    if (!(len > 0) || !std::isfinite(len))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'direction' = " << direction_
            << " must be a non-zero finite vector" << exit(FatalIOError);
    }
    direction_ /= len;
}


Foam::dem::bedMonitor::statistics Foam::dem::bedMonitor::compute
(
    const label n,
    const vector* x,
    const scalar* m,
    const label* phase,
    const label nPhases,
    const vector& origin,
    const vector& direction,
    const scalar fraction
)
{
    statistics s{0, 0, std::vector<scalar>(nPhases, 0)};
    std::vector<scalar> h(n), mPhase(nPhases, 0);
    scalar mTotal = 0;
    for (label i = 0; i < n; ++i)
    {
        h[i] = (x[i] - origin) & direction;
        mTotal += m[i];
        s.meanHeight += m[i]*h[i];
        mPhase[phase[i]] += m[i];
        s.phaseMeanHeight[phase[i]] += m[i]*h[i];
    }
    if (!(mTotal > 0)) return s;
    s.meanHeight /= mTotal;
    for (label ph = 0; ph < nPhases; ++ph)
    {
        if (mPhase[ph] > 0) s.phaseMeanHeight[ph] /= mPhase[ph];
    }
    std::vector<label> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort
    (
        order.begin(), order.end(),
        [&h](const label a, const label b) { return h[a] < h[b]; }
    );
    scalar below = 0;
    for (const label i : order)
    {
        below += m[i];
        s.height = h[i];
        if (below >= fraction*mTotal*(1 - 1e-12)) break;
    }
    return s;
}


void Foam::dem::bedMonitor::postStep(demCloud& cloud)
{
    const scalar t = cloud.time();
    if (t < lastWrite_ + writeInterval_*(1 - 1e-9)) return;
    lastWrite_ = t;
    const particleStore& p = cloud.particles();
    const materialTable& mat = cloud.materials();
    // In parallel the master gathers every processor's particles
    std::vector<vector> x(p.x(), p.x() + p.nOwned());
    std::vector<scalar> m(p.m(), p.m() + p.nOwned());
    std::vector<label> phase(p.phase(), p.phase() + p.nOwned());
    if (Pstream::parRun())
    {
        std::vector<std::vector<char>> out(Pstream::nProcs());
        std::vector<char>& b = out[Pstream::masterNo()];
        for (label i = 0; i < p.nOwned(); ++i)
        {
            byteExchange::append(b, x[i]);
            byteExchange::append(b, m[i]);
            byteExchange::append(b, phase[i]);
        }
        const std::vector<std::vector<char>> in(byteExchange::exchange(out));
        if (!Pstream::master()) return;
        x.clear();
        m.clear();
        phase.clear();
        for (const std::vector<char>& r : in)
        {
            const char* pos = r.data();
            while (pos < r.data() + r.size())
            {
                x.push_back(byteExchange::take<vector>(pos));
                m.push_back(byteExchange::take<scalar>(pos));
                phase.push_back(byteExchange::take<label>(pos));
            }
        }
    }
    if (!file_.valid())
    {
        mkDir(outputDir_);
        file_.reset(new OFstream(outputDir_/"bed.dat"));
        file_().precision(10);
        file_()
            << "# bed heights [m] along " << direction_ << " from " << origin_
            << "; bed height: " << fraction_ << " of the mass below" << nl
            << "# time height mean";
        for (label ph = 0; ph < mat.nPhases(); ++ph)
        {
            file_() << " mean_" << mat.name(ph);
        }
        file_() << nl;
    }
    const statistics s = compute
    (
        label(x.size()), x.data(), m.data(), phase.data(), mat.nPhases(),
        origin_, direction_, fraction_
    );
    OFstream& os = file_();
    os  << t << ' ' << s.height << ' ' << s.meanHeight;
    for (const scalar hp : s.phaseMeanHeight) os << ' ' << hp;
    os  << endl;
}


void Foam::dem::bedMonitor::writeState(dictionary& dict) const
{
    dict.add("lastWrite", lastWrite_);
}


void Foam::dem::bedMonitor::readState(const dictionary& dict)
{
    if (dict.found("lastWrite")) lastWrite_ = dict.get<scalar>("lastWrite");
}
