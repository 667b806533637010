/*---------------------------------------------------------------------------*\
Class
    Foam::dem::region

Description
    Abstract base of the run-time selectable closed regions of space used
    by the particle insertion (fillRegion) and the outlets (outsideRegion).

    A region answers whether a sphere of centre \f$x\f$ [m] and radius
    \f$r\f$ [m] lies entirely inside it (contains(x, r); inside(x) is
    contains(x, 0)), its bounding box, its volume \f$V\f$ [m^3], and draws
    uniformly distributed random points inside it by rejection in the
    bounding box shrunk by \f$r\f$.

    Random numbers come only from the std::mt19937_64 passed in, through
    uniform01() (53 bits of one draw), so a seed gives the same points with
    every compiler and standard library.

Usage
    \table
        Property | Description                          | Required | Default
        type     | box, cylinder or triSurface          | yes      |
    \endtable
    Example:
    \verbatim
    region
    {
        type    box;
        min     (0 0 0);
        max     (0.1 0.1 0.2);
    }
    \endverbatim

SourceFiles
    region.C
    regionNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_region_H
#define dem_region_H

#include "dictionary.H"
#include "boundBox.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include <random>

namespace Foam
{
namespace dem
{

class region
{
public:

    //- Runtime type information
    TypeName("region");

    declareRunTimeSelectionTable
    (
        autoPtr,
        region,
        dictionary,
        (const dictionary& dict, const fileName& surfaceDir),
        (dict, surfaceDir)
    );

    //- Construct null
    region() = default;

    //- No copy construct
    region(const region&) = delete;

    //- No copy assignment
    void operator=(const region&) = delete;

    //- Select from dictionary (keyword type); STL files in surfaceDir
    static autoPtr<region> New
    (
        const dictionary& dict,
        const fileName& surfaceDir = fileName::null
    );

    virtual ~region() = default;

    // Member Functions

        //- Uniform random number in [0, 1) from one draw of gen
        static scalar uniform01(std::mt19937_64& gen)
        {
            return scalar(gen() >> 11)*(1.0/9007199254740992.0);
        }

        //- True if the sphere (x, r) lies entirely inside the region
        virtual bool contains(const point& x, const scalar r) const = 0;

        //- True if the point is inside the region
        bool inside(const point& x) const { return contains(x, 0); }

        //- Bounding box [m]
        virtual boundBox bounds() const = 0;

        //- Volume [m^3]
        virtual scalar volume() const = 0;

        //- A uniformly distributed point with contains(x, r), by at most
        //  maxTries rejections in the bounding box; false if none found
        bool randomPoint
        (
            std::mt19937_64& gen,
            const scalar r,
            point& x,
            const label maxTries = 1000
        ) const;
};

} // End namespace dem
} // End namespace Foam

#endif
