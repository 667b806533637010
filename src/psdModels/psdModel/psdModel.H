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
    Foam::psdModel

Group
    grpPsdModels

Description
    Abstract base class of the run-time selectable particle size
    distributions (PSD) of the DEM particle insertion.

    A model describes the distribution of the diameter \f$d\f$ [m] on the
    hard bounds \f$[d_{min}, d_{max}]\f$ (every model is truncated to them).
    The user gives it on the basis named by the keyword \c basis:

      - \c number: the given density is the number density \f$f_n(d)\f$;
      - \c mass: the given density is the mass (volume) density
        \f$f_m(d)\f$ of a sieve analysis. It is converted to the number
        density that the DEM inserts,
        \f[
            f_n(d) = \frac{f_m(d)/d^3}{\int_{d_{min}}^{d_{max}}
                     f_m(x)/x^3 \, dx}
        \f]
        The conversion is tabulated once at construction: the number CDF
        is integrated on a grid of 4096 geometric intervals (refined to
        contain every break point of the given density) with five-point
        Gauss-Legendre quadrature per interval; sampling is by inverse
        transform with linear interpolation in that table (error of the
        CDF below 1e-7 for smooth densities) and cdf() interpolates it.

    Everything the engine reads refers to the number distribution:
    sample(), cdf() and the moments. Where a model has no convenient closed
    form, the moments are computed by the same Gauss-Legendre quadrature of
    the unnormalised number density \f$g(d)\f$ (basisPdf(), divided by
    \f$d^3\f$ for the mass basis) on the grid above:

    \f[
        \bar d_n = \frac{\int d\, g\, dd}{\int g\, dd},\quad
        \sigma_n^2 = \frac{\int (d - \bar d_n)^2 g\, dd}{\int g\, dd},\quad
        d_{43} = \frac{\int d^4 g\, dd}{\int d^3 g\, dd}
    \f]

    where \f$d_{43}\f$ is the mass-weighted mean diameter
    \f$\sum d^4/\sum d^3\f$ of the number distribution.

    Random numbers come only from the generator passed to sample(), through
    canonical() (53 bits of one std::mt19937_64 draw) and transforms of this
    library, so that a seed gives the same diameters with every compiler
    and standard library.

Usage
    Keywords common to every model:
    \table
        Property | Description                           | Required | Default
        type     | Model name: fixed, uniform, normal, logNormal, tabulated, fromFile | yes |
        basis    | Basis of the given distribution: number or mass | no | number
    \endtable
    An entry that the selected model does not know (a typo) is an error
    naming it, the dictionary and the nearest known keyword.

    Example (sub-dictionary of the DEM insertion):
    \verbatim
    sizeDistribution
    {
        type                normal;
        basis               number;
        mean                1.5e-3;
        standardDeviation   0.2e-3;
        minDiameter         1.0e-3;
        maxDiameter         2.0e-3;
    }
    \endverbatim

SourceFiles
    psdModel.C
    psdModelIO.C
    psdModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef psdModel_H
#define psdModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "Enum.H"
#include "scalarList.H"
#include "DynamicList.H"
#include "psdTable.H"

#include <random>
#include <string>
#include <utility>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class psdModel Declaration
\*---------------------------------------------------------------------------*/

class psdModel
{
public:

    // Public data types

        //- Basis of the given distribution
        enum class basis { number, mass };

        //- Names of the bases
        static const Enum<basis> basisNames;

        //- A line of a data file with its line number
        typedef std::pair<label, std::string> dataLine;


protected:

    // Protected data

        //- Name of the dictionary of the model (for messages)
        const fileName dictName_;

        //- Basis of the given distribution
        const basis basis_;

        //- Lower bound of the diameter [m]
        scalar minD_;

        //- Upper bound of the diameter [m]
        scalar maxD_;

        //- Number CDF converted from the mass basis (mass basis only)
        autoPtr<psdTable> massToNumber_;


    // Protected Member Functions

        //- Uniform random number in the open interval (0, 1)
        static scalar canonical(std::mt19937_64& gen);

        //- Read a scalar entry that must be > 0
        static scalar readPositive(const dictionary& dict, const word& key);

        //- Read minDiameter and maxDiameter, check 0 < min < max
        void readBounds(const dictionary& dict);

        //- Check that the entry key = value lies in [minD_, maxD_]
        void checkInBounds
        (
            const dictionary& dict,
            const word& key,
            const scalar value
        ) const;

        //- Unnormalised density of the given distribution, in its basis
        //  [1/m]. Needed by the generic quadrature and mass conversion;
        //  the default is a fatal error.
        virtual scalar basisPdf(const scalar d) const;

        //- Diameters where basisPdf may be discontinuous (ascending, with
        //  the bounds at the ends)
        virtual scalarList breakPoints() const;

        //- Unnormalised number density: basisPdf, over d^3 for mass basis
        scalar numberPdf(const scalar d) const;

        //- Integral of numberPdf(d)*(d - c)^k over the bounds
        scalar numberIntegral(const label k, const scalar c) const;

        //- Tabulate the number CDF of a mass-basis model in massToNumber_.
        //  Call at the end of the constructor of the derived class.
        void convertMassBasis(const dictionary& dict);

        //- Number CDF converted from the mass basis
        const psdTable& massToNumber() const;

        //- Name of the data file of keyword "file", expanded; fatal if it
        //  does not exist
        static fileName dataFile(const dictionary& dict);

        //- Convert a field of a data file read as text: true if all of it
        //  is one finite number of magnitude below 1e300 (not nan, inf or
        //  an overflowing 1e400)
        static bool readNumber(const std::string& text, scalar& value);

        //- Non-empty lines of a data file that do not start with '#'
        static List<dataLine> readDataLines
        (
            const dictionary& dict,
            const fileName& file
        );


public:

    //- Runtime type information
    TypeName("psdModel");


    // Declare runtime constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            psdModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from dictionary (reads basis)
        explicit psdModel(const dictionary& dict);

        //- No copy construct
        psdModel(const psdModel&) = delete;

        //- No copy assignment
        void operator=(const psdModel&) = delete;


    //- Select from dictionary (keyword type)
    static autoPtr<psdModel> New(const dictionary& dict);


    //- Destructor
    virtual ~psdModel() = default;


    // Member Functions

        //- Basis of the given distribution
        basis distributionBasis() const
        {
            return basis_;
        }

        //- True if the distribution was given by mass
        bool massBasis() const
        {
            return basis_ == basis::mass;
        }

        //- Lower bound of the diameter [m]
        scalar minDiameter() const
        {
            return minD_;
        }

        //- Upper bound of the diameter [m]
        scalar maxDiameter() const
        {
            return maxD_;
        }

        //- Draw one diameter [m] from the NUMBER distribution (mass basis
        //  converted), using only gen
        virtual scalar sample(std::mt19937_64& gen) const = 0;

        //- Mean diameter of the (truncated) number distribution [m]
        virtual scalar numberMean() const;

        //- Standard deviation of the (truncated) number distribution [m]
        virtual scalar numberStdDev() const;

        //- Mass-weighted mean diameter sum(d^4)/sum(d^3) of the number
        //  distribution [m]
        virtual scalar massMean() const;

        //- Number CDF F_n(d) []
        virtual scalar cdf(const scalar d) const = 0;

        //- Write a summary (type, basis, bounds, moments)
        virtual void report(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
