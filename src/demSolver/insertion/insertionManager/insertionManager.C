#include "insertionManager.H"
#include "demCloud.H"
#include "injectionModel.H"
#include "outletModel.H"
#include "monitorModel.H"
#include "domainGuard.H"
#include "wallRelease.H"
#include "wall.H"

namespace
{

//- The dictionary entries of an optional sub-dictionary
const Foam::dictionary* group(const Foam::dictionary& d, const Foam::word& k)
{
    if (!d.found(k)) return nullptr;
    const Foam::dictionary& g = d.subDict(k);
    for (const Foam::entry& e : g)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(g)
                << "Entry '" << e.keyword() << "' of '" << k
                << "' is not a dictionary" << Foam::exit(Foam::FatalIOError);
        }
    }
    return &g;
}

}


std::shared_ptr<Foam::dem::massLedger>
Foam::dem::insertionManager::addFunctions
(
    demCloud& cloud,
    const dictionary& demDict,
    const fileName& caseDir,
    const fileName& outputRoot
)
{
    auto ledger = std::make_shared<massLedger>(cloud.materials().nPhases());
    ledger->addExisting(cloud.particles());
    const fileName surfaceDir =
        caseDir.empty() ? fileName::null : caseDir/"constant"/"triSurface";

    if (const dictionary* g = group(demDict, "injection"))
    {
        for (const entry& e : *g)
        {
            cloud.addFunction
            (
                injectionModel::New
                (
                    e.keyword(), e.dict(), cloud, surfaceDir, ledger
                ).ptr()
            );
        }
    }
    std::vector<const outletModel*> outlets;
    if (const dictionary* g = group(demDict, "outlets"))
    {
        for (const entry& e : *g)
        {
            outletModel* o =
                outletModel::New(e.keyword(), e.dict(), surfaceDir, ledger).ptr();
            outlets.push_back(o);
            cloud.addFunction(o);
        }
    }
    if (demDict.found("domain"))
    {
        cloud.addFunction
        (
            new domainGuard
            (
                demDict.subDict("domain"), cloud.particles(), ledger, outlets
            )
        );
    }
    // Walls that go once the bed has settled (a hopper's gate)
    if (demDict.found("walls"))
    {
        const dictionary& wd = demDict.subDict("walls");
        for (wall& w : cloud.walls())
        {
            const dictionary* d = wd.findDict(w.name());
            if (d && d->found("openWhen"))
            {
                cloud.addFunction(new wallRelease(w, d->subDict("openWhen")));
            }
        }
    }
    if (const dictionary* g = group(demDict, "monitors"))
    {
        for (const entry& e : *g)
        {
            const fileName dir =
                outputRoot/e.keyword()/Foam::name(cloud.time());
            cloud.addFunction
            (
                monitorModel::New
                (
                    e.keyword(), e.dict(), cloud, dir, ledger
                ).ptr()
            );
        }
    }
    return ledger;
}
