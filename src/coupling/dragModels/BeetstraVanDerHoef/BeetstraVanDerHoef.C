/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dpmFoam: CFD-DEM on OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dpmFoam, built on OpenFOAM (GPL v3 or later).
\*---------------------------------------------------------------------------*/

#include "BeetstraVanDerHoef.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(BeetstraVanDerHoef, 0);
    addToRunTimeSelectionTable(dragModel, BeetstraVanDerHoef, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::BeetstraVanDerHoef::BeetstraVanDerHoef
(
    const dictionary& dict,
    const dictionary& coeffs,
    const formulation form
)
:
    dragLaw<BeetstraVanDerHoef>(dict, coeffs, form),
    polydisperse_(coeffs.getOrDefault<bool>("polydisperse", true))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dragModels::BeetstraVanDerHoef::report(Ostream& os) const
{
    os  << "Drag: " << type() << " ("
        << (polydisperse_ ? "polydisperse" : "monodisperse")
        << "), formulation " << formulationNames[formulation_]
        << ", alphaMin " << alphaMin_ << endl;
}


// ************************************************************************* //
