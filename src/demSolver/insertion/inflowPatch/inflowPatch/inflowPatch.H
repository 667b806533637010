/*---------------------------------------------------------------------------*\
Class
    Foam::dem::inflowPatch

Description
    Abstract base of the run-time selectable planar patches through which
    massInflow injects particles: centre \f$ c \f$ [m], unit normal
    \f$ n \f$, area \f$ A \f$ [m^2], bounding box, and uniformly
    distributed random points on the patch.

Usage
    \table
        Property | Description                          | Required | Default
        type     | disc or polygon                      | yes      |
    \endtable
    Example:
    \verbatim
    patch { type disc; centre (0 0 0.3); normal (0 0 1); radius 0.02; }
    \endverbatim

SourceFiles
    inflowPatch.C
    inflowPatchNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_inflowPatch_H
#define dem_inflowPatch_H

#include "dictionary.H"
#include "boundBox.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include <random>

namespace Foam
{
namespace dem
{

class inflowPatch
{
public:

    //- Runtime type information
    TypeName("inflowPatch");

    declareRunTimeSelectionTable
    (
        autoPtr,
        inflowPatch,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    //- Construct null
    inflowPatch() = default;

    //- No copy construct
    inflowPatch(const inflowPatch&) = delete;

    //- No copy assignment
    void operator=(const inflowPatch&) = delete;

    //- Select from dictionary (keyword type)
    static autoPtr<inflowPatch> New(const dictionary& dict);

    virtual ~inflowPatch() = default;

    // Member Functions

        //- Centre [m]
        virtual point centre() const = 0;

        //- Unit normal
        virtual vector normal() const = 0;

        //- Area [m^2]
        virtual scalar area() const = 0;

        //- Bounding box of the patch [m]
        virtual boundBox bounds() const = 0;

        //- A uniformly distributed random point on the patch
        virtual point randomPoint(std::mt19937_64& gen) const = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
