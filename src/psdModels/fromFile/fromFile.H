/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dpmFoam: CFD-DEM on OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dpmFoam, built on OpenFOAM (GPL v3 or later).
Class
    Foam::psdModels::fromFile

Group
    grpPsdModels

Description
    The exact list of particle diameters \f$d_i\f$, \f$i = 1 \dots N\f$ [m],
    read from one column of a CSV file (e.g. measured particles, or the
    output of another simulation).

    The bounds are the smallest and largest diameter of the list.

      - Number basis: every entry is one particle. sample() draws an entry
        with equal probability 1/N; a caller that wants the particles in
        the order of the file uses diameters().
      - Mass basis: every entry carries the same mass, so the number weight
        of entry i is
        \f$w_i = d_i^{-3} / \sum_j d_j^{-3}\f$; sample() draws entry i with
        probability \f$w_i\f$.

    The number CDF is the (weighted) empirical step function
    \f$F_n(d) = \sum_{d_i \le d} w_i\f$, and the moments are the weighted
    sums, e.g. \f$d_{43} = \sum w_i d_i^4 / \sum w_i d_i^3\f$.

    CSV format: fields separated by \c separator (one character), white
    space around fields and double quotes are stripped; lines starting
    with # and empty lines are ignored. With \c header true the first
    remaining line holds the column names.

    HDF5 files (.h5, .hdf5): the float64 one-dimensional dataset
    \c dataset (default /particles/d). A DEM checkpoint
    (doc/fileFormats.md) is read through the checkpoint reader
    (checkpointFile, src/fileFormats: format checks, checksums verified);
    with \c phase, only the entries whose <group>/phase index names that
    phase in /phases/name (checkpoints only). Another HDF5 file's dataset
    is verified if it has a checksum attribute. \c column, \c header,
    \c separator given for an HDF5 file, or \c dataset, \c phase for a
    CSV file, are errors.

Usage
    \table
        Property  | Description                                  | Required | Default
        type      | fromFile                                     | yes      |
        file      | CSV file; expanded, e.g. "<constant>/psd/particles.csv" | yes |
        column    | Column name (needs a header) or 0-based index | yes     |
        header    | First line holds the column names            | no  | true for a column name, else false
        separator | Field separator                              | no       | ","
        basis     | number or mass                               | no       | number
        dataset   | HDF5: dataset of the diameters, quoted path   | no       | "/particles/d"
        phase     | HDF5: take only this phase (by name)         | no       | all
    \endtable

    Example:
    \verbatim
    sizeDistribution
    {
        type        fromFile;
        file        "<constant>/psd/particles.csv";
        column      diameter;
    }
    \endverbatim
    From a checkpoint, the fines only:
    \verbatim
    sizeDistribution
    {
        type fromFile; file "../bed/checkpoints/demState_0.5.h5";
        dataset "/particles/d"; phase fines;
    }
    \endverbatim

SourceFiles
    fromFile.C

\*---------------------------------------------------------------------------*/

#ifndef psdModels_fromFile_H
#define psdModels_fromFile_H

#include "psdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{

/*---------------------------------------------------------------------------*\
                           Class fromFile Declaration
\*---------------------------------------------------------------------------*/

class fromFile
:
    public psdModel
{
    // Private data

        //- Diameters in the order of the file [m]
        scalarList diameters_;

        //- Diameters in ascending order [m]
        scalarList sorted_;

        //- Cumulative number weights of sorted_ (last = 1) []
        scalarList cumWeight_;


    // Private Member Functions

        //- Read the column of the CSV file
        static scalarList readDiameters(const dictionary& dict);

        //- Read the diameters of an HDF5 file (e.g. a DEM checkpoint)
        static scalarList readHdf5Diameters(const dictionary& dict);

        //- Weighted sum of (d - c)^k over the list
        scalar weightedSum(const label k, const scalar c) const;


public:

    //- Runtime type information
    TypeName("fromFile");


    // Constructors

        //- Construct from dictionary
        explicit fromFile(const dictionary& dict);


    //- Destructor
    virtual ~fromFile() = default;


    // Member Functions

        //- The diameters in the order of the file [m]
        const scalarList& diameters() const
        {
            return diameters_;
        }

        //- Draw a diameter [m] of the list (number weights)
        virtual scalar sample(std::mt19937_64& gen) const;

        //- Weighted mean [m]
        virtual scalar numberMean() const;

        //- Weighted standard deviation (population) [m]
        virtual scalar numberStdDev() const;

        //- Weighted sum(d^4)/sum(d^3) [m]
        virtual scalar massMean() const;

        //- Empirical number CDF
        virtual scalar cdf(const scalar d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace psdModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
