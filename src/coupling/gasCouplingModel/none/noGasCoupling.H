/*---------------------------------------------------------------------------*\
Class
    Foam::noGasCoupling

Description
    Granular flow without gas (gasCoupling none, the default): the DEM
    sub-cycles to the end of each time step of controlDict; no fluid field
    is created or solved.

Usage
    \verbatim
    gasCoupling none;
    \endverbatim

SourceFiles
    noGasCoupling.C
\*---------------------------------------------------------------------------*/
#ifndef noGasCoupling_H
#define noGasCoupling_H

#include "gasCouplingModel.H"

namespace Foam
{

class noGasCoupling
:
    public gasCouplingModel
{
public:

    TypeName("none");

    noGasCoupling
    (
        const dictionary& dict,
        const fvMesh& mesh,
        dem::demCloud& cloud
    );

    label evolve(const scalar tEnd) override
    {
        return cloud_.evolveTo(tEnd);
    }
};

} // End namespace Foam

#endif
