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

#include "psdModel.H"
#include "demDictRead.H"
#include "HashTable.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::psdModel> Foam::psdModel::New(const dictionary& dict)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "psdModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    // Entries of each model (and type, basis): a typo is an error naming
    // the nearest known keyword, not a silent default
    static const HashTable<wordList> known
    ({
        {"fixed", wordList({"diameter"})},
        {"uniform", wordList({"minDiameter", "maxDiameter"})},
        {
            "normal",
            wordList({"mean", "standardDeviation", "minDiameter", "maxDiameter"})
        },
        {
            "logNormal",
            wordList
            ({
                "mean", "standardDeviation", "muLn", "sigmaLn",
                "minDiameter", "maxDiameter"
            })
        },
        {"tabulated", wordList({"file", "tableType"})},
        {
            "fromFile",
            wordList({"file", "column", "header", "separator", "dataset", "phase"})
        }
    });
    if (known.found(modelType))
    {
        wordList keys({"type", "basis"});
        keys.append(known[modelType]);
        dem::checkKeywords(dict, keys);
    }

    return autoPtr<psdModel>(cstrIter()(dict));
}


// ************************************************************************* //
