/*---------------------------------------------------------------------------*\
Class
    Foam::dem::monitorModel

Description
    Abstract base of the run-time selectable monitors: cloudFunctions that
    read the cloud and the shared massLedger after each step and write
    results into their output directory (postProcessing/<name>/<startTime>
    of the case).

Usage
    \table
        Property | Description                          | Required | Default
        type     | discharge or bed                     | yes      |
    \endtable
    Example:
    \verbatim
    monitors
    {
        discharge { type discharge; fines fines; nSamples 20; startTime 0.5; }
    }
    \endverbatim

SourceFiles
    monitorModel.C
    monitorModelNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_monitorModel_H
#define dem_monitorModel_H

#include "cloudFunction.H"
#include "massLedger.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include <memory>

namespace Foam
{
namespace dem
{

class demCloud;

class monitorModel
:
    public cloudFunction
{
protected:

    //- Shared mass book-keeping
    std::shared_ptr<massLedger> ledger_;

    //- Output directory
    fileName outputDir_;

public:

    //- Runtime type information
    TypeName("monitorModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        monitorModel,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const demCloud& cloud,
            const fileName& outputDir,
            const std::shared_ptr<massLedger>& ledger
        ),
        (name, dict, cloud, outputDir, ledger)
    );

    //- Construct from name, output directory and ledger
    monitorModel
    (
        const word& name,
        const fileName& outputDir,
        const std::shared_ptr<massLedger>& ledger
    );

    //- Select from dictionary (keyword type)
    static autoPtr<monitorModel> New
    (
        const word& name,
        const dictionary& dict,
        const demCloud& cloud,
        const fileName& outputDir,
        const std::shared_ptr<massLedger>& ledger
    );

    virtual ~monitorModel() = default;

    const fileName& outputDir() const { return outputDir_; }
};

} // End namespace dem
} // End namespace Foam

#endif
