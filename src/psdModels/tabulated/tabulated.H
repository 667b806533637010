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
    Foam::psdModels::tabulated

Group
    grpPsdModels

Description
    User-defined distribution given as a table of a PDF or a CDF in a file
    of the case.

    File format: two columns, diameter \f$d_i\f$ [m] and value, separated
    by white space or commas; lines starting with # and empty lines are
    ignored; any number of rows (at least two). The diameters must be
    positive and strictly ascending; they are the bounds
    \f$[d_0, d_{N-1}]\f$ of the distribution.

      - \c tableType \c cdf: values \f$F_i\f$ with \f$F_0 = 0\f$,
        nondecreasing, \f$F_{N-1} > 0\f$. They are normalised by
        \f$F_{N-1}\f$, so cumulative percentages (e.g. % passing of a sieve
        analysis) may be given directly.
      - \c tableType \c pdf: values \f$f_i \ge 0\f$ [1/m] with a positive
        integral; the CDF is integrated with the trapezoidal rule,
        \f$F_{i+1} = F_i + (f_i + f_{i+1})(d_{i+1} - d_i)/2\f$, and
        normalised.

    The distribution is the piecewise-linear CDF through \f$(d_i, F_i)\f$
    (constant density on each interval, see psdTable). Number basis:
    sampled by inverse transform with linear interpolation of the CDF, and
    cdf() interpolates the table. Mass basis: the table is the mass
    distribution and is converted to the number distribution as described
    in psdModel (the conversion grid contains every table diameter).

Usage
    \table
        Property  | Description                                  | Required | Default
        type      | tabulated                                    | yes      |
        file      | Table file; expanded, e.g. "<constant>/psd/fines.dat" | yes |
        tableType | pdf or cdf                                   | yes      |
        basis     | number or mass                               | no       | number
    \endtable

    Example:
    \verbatim
    sizeDistribution
    {
        type        tabulated;
        file        "<constant>/psd/fines.dat";
        tableType   cdf;
        basis       mass;
    }
    \endverbatim

    with constant/psd/fines.dat:
    \verbatim
    # d [m]   cumulative mass fraction passing
    1.0e-4    0
    2.0e-4    0.35
    4.0e-4    0.9
    8.0e-4    1
    \endverbatim

SourceFiles
    tabulated.C

\*---------------------------------------------------------------------------*/

#ifndef psdModels_tabulated_H
#define psdModels_tabulated_H

#include "psdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{

/*---------------------------------------------------------------------------*\
                          Class tabulated Declaration
\*---------------------------------------------------------------------------*/

class tabulated
:
    public psdModel
{
public:

    // Public data types

        //- Meaning of the second column
        enum class tableType { pdf, cdf };

        //- Names of the table types
        static const Enum<tableType> tableTypeNames;


private:

    // Private data

        //- The given distribution (given basis)
        autoPtr<psdTable> table_;


    // Private Member Functions

        //- Read and check the file; return the normalised CDF table
        static autoPtr<psdTable> readTable(const dictionary& dict);


protected:

    // Protected Member Functions

        //- Piecewise-constant density of the given basis
        virtual scalar basisPdf(const scalar d) const;

        //- The table diameters
        virtual scalarList breakPoints() const;


public:

    //- Runtime type information
    TypeName("tabulated");


    // Constructors

        //- Construct from dictionary
        explicit tabulated(const dictionary& dict);


    //- Destructor
    virtual ~tabulated() = default;


    // Member Functions

        //- The given table (normalised CDF, given basis)
        const psdTable& table() const
        {
            return *table_;
        }

        //- Draw a diameter [m] from the number distribution
        virtual scalar sample(std::mt19937_64& gen) const;

        //- Number CDF
        virtual scalar cdf(const scalar d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace psdModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
