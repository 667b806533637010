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

#include "psdTable.H"
#include "error.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdTable::psdTable(const scalarList& d, const scalarList& F)
:
    d_(d),
    F_(F)
{
    if (d_.size() < 2 || d_.size() != F_.size() || F_.last() <= 0)
    {
        FatalErrorInFunction
            << "Invalid table: " << d_.size() << " diameters, "
            << F_.size() << " values, last value "
            << (F_.size() ? F_.last() : 0)
            << abort(FatalError);
    }

    const scalar total = F_.last();
    for (scalar& Fi : F_)
    {
        Fi /= total;
    }
    F_.first() = 0;
    F_.last() = 1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdTable::cdf(const scalar d) const
{
    if (d <= d_.first())
    {
        return 0;
    }
    if (d >= d_.last())
    {
        return 1;
    }

    const label j = std::upper_bound(d_.begin(), d_.end(), d) - d_.begin();
    const label i = j - 1;

    return F_[i] + (F_[j] - F_[i])*(d - d_[i])/(d_[j] - d_[i]);
}


Foam::scalar Foam::psdTable::pdf(const scalar d) const
{
    if (d < d_.first() || d > d_.last())
    {
        return 0;
    }

    label j = std::upper_bound(d_.begin(), d_.end(), d) - d_.begin();
    j = std::min(j, d_.size() - 1);
    const label i = j - 1;

    return (F_[j] - F_[i])/(d_[j] - d_[i]);
}


Foam::scalar Foam::psdTable::inverse(const scalar u) const
{
    // First node with F >= u; F_[0] = 0 < u, so j >= 1 and F_[j-1] < u
    label j = std::lower_bound(F_.begin() + 1, F_.end(), u) - F_.begin();
    j = std::min(j, F_.size() - 1);
    const label i = j - 1;

    const scalar dF = F_[j] - F_[i];
    if (dF <= 0)
    {
        return d_[j];
    }

    return d_[i] + (d_[j] - d_[i])*(u - F_[i])/dF;
}


// ************************************************************************* //
