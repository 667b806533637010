#include "Pstream.H"
#include "dischargeMonitor.H"
#include "demCloud.H"
#include "demDictRead.H"
#include "OSspecific.H"
#include "wall.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(dischargeMonitor, 0);
    addToRunTimeSelectionTable(monitorModel, dischargeMonitor, dictionary);
}
}


Foam::dem::dischargeMonitor::dischargeMonitor
(
    const word& name,
    const dictionary& dict,
    const demCloud& cloud,
    const fileName& outputDir,
    const std::shared_ptr<massLedger>& ledger
)
:
    monitorModel(name, outputDir, ledger),
    fines_(-1),
    nSamples_(readCountInRangeOrDefault(dict, "nSamples", 20, 1, labelMax)),
    startTime_
    (
        readScalarInRangeOrDefault(dict, "startTime", -unbounded, -unbounded, unbounded)
    ),
    writeInterval_
    (
        readScalarInRangeOrDefault(dict, "writeInterval", 0.01, 0, unbounded)
    ),
    startWith_(-1),
    lastWrite_(-unbounded),
    started_(false),
    M0_(0),
    M0fines_(0),
    firstEvent_(0)
{
    const word finesName(dict.get<word>("fines"));
    const materialTable& mat = cloud.materials();
    for (label ph = 0; ph < mat.nPhases(); ++ph)
    {
        if (mat.name(ph) == finesName) fines_ = ph;
    }
    if (fines_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'fines': unknown phase '" << finesName << "'"
            << exit(FatalIOError);
    }
    if (dict.found("startWith"))
    {
        const word w(dict.get<word>("startWith"));
        if (dict.found("startTime"))
        {
            FatalIOErrorInFunction(dict)
                << "Entries 'startTime' and 'startWith' exclude each other"
                << exit(FatalIOError);
        }
        forAll(cloud.walls(), wi)
        {
            if (cloud.walls()[wi].name() == w) startWith_ = wi;
        }
        if (startWith_ < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'startWith': no wall '" << w << "'"
                << exit(FatalIOError);
        }
        startTime_ = unbounded;
    }
}


std::vector<Foam::dem::dischargeMonitor::samplePoint>
Foam::dem::dischargeMonitor::segregationCurve
(
    const std::vector<massLedger::event>& events,
    const size_t first,
    const label finesPhase,
    const scalar M0,
    const scalar M0fines,
    const label K
)
{
    std::vector<samplePoint> curve;
    scalar Md = 0;
    for (size_t k = first; k < events.size(); ++k) Md += events[k].m;
    if (Md <= 0 || M0 <= 0 || M0fines <= 0) return curve;
    const scalar Ms = Md/K;
    std::vector<scalar> mass(K, 0), fines(K, 0);
    scalar c = 0;
    for (size_t k = first; k < events.size(); ++k)
    {
        const scalar m = events[k].m;
        const label j = min(K - 1, label(std::floor((c + 0.5*m)/Ms)));
        mass[j] += m;
        if (events[k].phase == finesPhase) fines[j] += m;
        c += m;
    }
    const scalar x0 = M0fines/M0;
    scalar cum = 0;
    for (label j = 0; j < K; ++j)
    {
        cum += mass[j];
        if (mass[j] > 0)
        {
            curve.push_back({cum/M0, fines[j]/mass[j]/x0, mass[j]});
        }
    }
    return curve;
}


std::vector<Foam::dem::dischargeMonitor::samplePoint>
Foam::dem::dischargeMonitor::segregation() const
{
    if (!started_) return {};
    return segregationCurve
    (
        ledger_->events(), firstEvent_, fines_, M0_, M0fines_, nSamples_
    );
}


void Foam::dem::dischargeMonitor::writeSegregation() const
{
    if (!Pstream::master()) return;
    mkDir(outputDir_);
    OFstream os(outputDir_/"segregation.dat");
    os  << "# segregation curve: " << nSamples_ << " equal-mass samples, "
        << "initial mass " << M0_ << " kg, fines mass fraction "
        << (M0_ > 0 ? M0fines_/M0_ : 0) << nl
        << "# gammaBar gammaF_N sampleMass[kg]" << nl;
    for (const samplePoint& s : segregation())
    {
        os  << s.gammaBar << ' ' << s.gammaF << ' ' << s.mass << nl;
    }
}


void Foam::dem::dischargeMonitor::write(const demCloud& cloud)
{
    const particleStore& p = cloud.particles();
    const materialTable& mat = cloud.materials();
    ledger_->sync();
    if (!ledger_->balanced(p))
    {
        FatalErrorInFunction
            << "Monitor " << name() << ": mass ledger out of balance at t = "
            << cloud.time() << " (particles added or removed outside the "
            << "injection models and outlets)" << abort(FatalError);
    }
    std::vector<scalar> inDomain(mat.nPhases());
    for (label ph = 0; ph < mat.nPhases(); ++ph)
    {
        inDomain[ph] = massLedger::toScalar(massLedger::exactInDomainAll(p, ph));
    }
    if (started_) writeSegregation();
    if (!Pstream::master()) return;
    if (!dischargeFile_.valid())
    {
        mkDir(outputDir_);
        dischargeFile_.reset(new OFstream(outputDir_/"discharge.dat"));
        OFstream& os = dischargeFile_();
        os  << "# time";
        for (label ph = 0; ph < mat.nPhases(); ++ph)
        {
            os  << " discharged_" << mat.name(ph);
        }
        os  << " discharged_total";
        for (label ph = 0; ph < mat.nPhases(); ++ph)
        {
            os  << " inDomain_" << mat.name(ph);
        }
        os  << nl;
    }
    OFstream& os = dischargeFile_();
    os  << cloud.time();
    scalar total = 0;
    for (label ph = 0; ph < mat.nPhases(); ++ph)
    {
        os  << ' ' << ledger_->massRemoved(ph);
        total += ledger_->massRemoved(ph);
    }
    os  << ' ' << total;
    for (label ph = 0; ph < mat.nPhases(); ++ph)
    {
        os  << ' ' << inDomain[ph];
    }
    os  << endl;
}


void Foam::dem::dischargeMonitor::postStep(demCloud& cloud)
{
    const scalar t = cloud.time();
    if (!started_ && startWith_ >= 0)
    {
        // The step its wall went (by its time or its openWhen)
        const wall& w = cloud.walls()[startWith_];
        if (!w.active(t) && t >= w.activeFrom()) startTime_ = w.activeUntil();
    }
    if (!started_ && t >= startTime_)
    {
        started_ = true;
        ledger_->sync();
        const particleStore& p = cloud.particles();
        for (label ph = 0; ph < cloud.materials().nPhases(); ++ph)
        {
            const scalar m =
                massLedger::toScalar(massLedger::exactInDomainAll(p, ph));
            M0_ += m;
            if (ph == fines_) M0fines_ = m;
        }
        // Particles removed at or after startTime (outlets may act before
        // this monitor in the same step) belong to the initial packing
        const std::vector<massLedger::event>& ev = ledger_->events();
        firstEvent_ = ev.size();
        while (firstEvent_ > 0 && ev[firstEvent_ - 1].time >= startTime_)
        {
            --firstEvent_;
            M0_ += ev[firstEvent_].m;
            if (ev[firstEvent_].phase == fines_) M0fines_ += ev[firstEvent_].m;
        }
    }
    if (t >= lastWrite_ + writeInterval_*(1 - 1e-9))
    {
        lastWrite_ = t;
        write(cloud);
    }
}


void Foam::dem::dischargeMonitor::writeState(dictionary& dict) const
{
    dict.add("started", started_);
    dict.add("M0", M0_);
    dict.add("M0fines", M0fines_);
    dict.add("firstEvent", label(firstEvent_));
    dict.add("lastWrite", lastWrite_);
}


void Foam::dem::dischargeMonitor::readState(const dictionary& dict)
{
    // A state written before the monitor kept one: keep the defaults
    if (!dict.found("started")) return;
    started_ = dict.get<bool>("started");
    M0_ = dict.get<scalar>("M0");
    M0fines_ = dict.get<scalar>("M0fines");
    firstEvent_ = size_t(dict.get<label>("firstEvent"));
    lastWrite_ = dict.get<scalar>("lastWrite");
}
