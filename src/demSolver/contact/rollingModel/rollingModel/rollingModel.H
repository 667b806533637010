/*---------------------------------------------------------------------------*\
Class
    Foam::dem::rollingModel

Description
    Base class of the rolling-resistance models (keyword rollingModel of
    demProperties, default none). A model returns the rolling torque on
    particle i of a contact; the other body receives its opposite.

SourceFiles
    rollingModel.C
    rollingModelNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_rollingModel_H
#define dem_rollingModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contactGeometry.H"
#include "pairCoeffs.H"

namespace Foam
{
namespace dem
{

class rollingModel
{
public:

    TypeName("rollingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        rollingModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    rollingModel() = default;

    //- Select by demProperties' rollingModel (default none)
    static autoPtr<rollingModel> New(const dictionary& demDict);

    virtual ~rollingModel() = default;

    //- True if the model never produces a torque
    virtual bool inactive() const { return false; }

    //- Rolling torque on i [N m]
    virtual vector torque
    (
        const contactGeometry& g,
        const scalar fn,
        const pairCoeffs& c
    ) const = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
