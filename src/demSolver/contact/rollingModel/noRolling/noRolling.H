/*---------------------------------------------------------------------------*\
Class
    Foam::dem::noRolling

Description
    No rolling resistance (rollingModel none, the default).

SourceFiles
    noRolling.C
\*---------------------------------------------------------------------------*/
#ifndef dem_noRolling_H
#define dem_noRolling_H

#include "rollingModel.H"

namespace Foam
{
namespace dem
{

class noRolling
:
    public rollingModel
{
public:

    TypeName("none");

    explicit noRolling(const dictionary&) {}

    bool inactive() const override { return true; }

    vector torque
    (
        const contactGeometry&,
        const scalar,
        const pairCoeffs&
    ) const override
    {
        return Zero;
    }
};

} // End namespace dem
} // End namespace Foam

#endif
