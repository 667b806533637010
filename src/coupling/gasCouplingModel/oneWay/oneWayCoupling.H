/*---------------------------------------------------------------------------*\
Class
    Foam::oneWayCoupling

Description
    gasCoupling oneWay: see vansCoupling.

SourceFiles
    oneWayCoupling.C
\*---------------------------------------------------------------------------*/
#ifndef oneWayCoupling_H
#define oneWayCoupling_H

#include "vansCoupling.H"

namespace Foam
{

class oneWayCoupling
:
    public vansCoupling
{
public:

    TypeName("oneWay");

    oneWayCoupling
    (
        const dictionary& dict,
        const fvMesh& mesh,
        dem::demCloud& cloud
    );
};

} // End namespace Foam

#endif
