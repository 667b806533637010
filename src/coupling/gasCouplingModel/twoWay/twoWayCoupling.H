/*---------------------------------------------------------------------------*\
Class
    Foam::twoWayCoupling

Description
    gasCoupling twoWay: see vansCoupling.

SourceFiles
    twoWayCoupling.C
\*---------------------------------------------------------------------------*/
#ifndef twoWayCoupling_H
#define twoWayCoupling_H

#include "vansCoupling.H"

namespace Foam
{

class twoWayCoupling
:
    public vansCoupling
{
public:

    TypeName("twoWay");

    twoWayCoupling
    (
        const dictionary& dict,
        const fvMesh& mesh,
        dem::demCloud& cloud
    );
};

} // End namespace Foam

#endif
