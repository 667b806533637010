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

#include "dragModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::dragModel> Foam::dragModel::New
(
    const dictionary& dict,
    const formulation form
)
{
    const bool hasDrag = dict.found("drag");
    const bool hasDragModel = dict.found("dragModel");

    if (hasDrag == hasDragModel)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " must give the drag law by"
            << " one keyword, 'drag' or 'dragModel', not "
            << (hasDrag ? "both" : "neither") << nl
            << "Valid drag laws: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word key(hasDrag ? "drag" : "dragModel");
    const word modelType(dict.get<word>(key));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " " << modelType << " in dictionary "
            << dict.name() << nl
            << "Valid drag laws: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    autoPtr<dragModel> model
    (
        cstrIter()(dict, dict.subOrEmptyDict(modelType + "Coeffs"), form)
    );
    model->report(Info);

    return model;
}


// ************************************************************************* //
