/*---------------------------------------------------------------------------*\
Class
    Foam::dem::insertionManager

Description
    Reads the injection models, outlets and monitors from demProperties
    and adds them to a demCloud (addFunction) in this order: injection,
    outlets, the domainGuard (if there is a domain box), monitors (each
    group in dictionary order). All of them share one massLedger, which is
    returned; the particles already in the cloud are booked as inserted.

    STL files (triSurface regions) are read from <caseDir>/constant/
    triSurface; monitor \c name writes into
    <outputRoot>/<name>/<cloud time>. See doc/insertion.md.

Usage
    \table
        Property  | Description                         | Required | Default
        injection | injectionModel dictionaries         | no       |
        outlets   | outletModel dictionaries            | no       |
        monitors  | monitorModel dictionaries           | no       |
        domain    | domain box, see domainGuard         | no       |
    \endtable
    Example (in constant/demProperties):
    \verbatim
    injection
    {
        bed { type fillRegion; region { type box; min (0 0 0); max (0.1 0.1 0.1); }
              phases { glass { volumeFraction 0.3; } } }
    }
    outlets
    {
        bottom { type plane; point (0 0 -0.01); normal (0 0 -1); openTime 0.5; }
    }
    monitors
    {
        discharge { type discharge; fines glass; nSamples 20; startTime 0.5; }
    }
    \endverbatim

SourceFiles
    insertionManager.C
\*---------------------------------------------------------------------------*/
#ifndef dem_insertionManager_H
#define dem_insertionManager_H

#include "massLedger.H"
#include "dictionary.H"
#include <memory>

namespace Foam
{
namespace dem
{

class demCloud;

class insertionManager
{
public:

    //- Add the functions of demDict to the cloud; returns the ledger
    static std::shared_ptr<massLedger> addFunctions
    (
        demCloud& cloud,
        const dictionary& demDict,
        const fileName& caseDir,
        const fileName& outputRoot
    );
};

} // End namespace dem
} // End namespace Foam

#endif
