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

#include "standardNormal.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Acklam's rational approximation of the inverse normal CDF
constexpr double a[6] =
{
    -3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
    1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00
};
constexpr double b[5] =
{
    -5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
    6.680131188771972e+01, -1.328068155288572e+01
};
constexpr double c[6] =
{
    -7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
    -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00
};
constexpr double d[4] =
{
    7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
    3.754408661907416e+00
};

// Lower-tail approximation, for p < 0.02425
double lowerTail(const double p)
{
    const double q = std::sqrt(-2.0*std::log(p));
    return
        (((((c[0]*q + c[1])*q + c[2])*q + c[3])*q + c[4])*q + c[5])
       /((((d[0]*q + d[1])*q + d[2])*q + d[3])*q + 1.0);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

Foam::scalar Foam::standardNormal::Phi(const scalar x)
{
    return 0.5*std::erfc(-x/std::sqrt(2.0));
}


Foam::scalar Foam::standardNormal::Q(const scalar x)
{
    return 0.5*std::erfc(x/std::sqrt(2.0));
}


Foam::scalar Foam::standardNormal::PhiInv(const scalar p)
{
    const double pLow = 0.02425;

    double x;
    if (p < pLow)
    {
        x = lowerTail(p);
    }
    else if (p > 1.0 - pLow)
    {
        x = -lowerTail(1.0 - p);
    }
    else
    {
        const double q = p - 0.5;
        const double r = q*q;
        x =
            (((((a[0]*r + a[1])*r + a[2])*r + a[3])*r + a[4])*r + a[5])*q
           /(((((b[0]*r + b[1])*r + b[2])*r + b[3])*r + b[4])*r + 1.0);
    }

    // One Halley step; the error is taken in the tail nearer to x
    const double e = (x < 0) ? Phi(x) - p : (1.0 - p) - Q(x);
    const double u =
        e*std::sqrt(constant::mathematical::twoPi)*std::exp(0.5*x*x);

    return x - u/(1.0 + 0.5*x*u);
}


Foam::scalar Foam::standardNormal::sampleTruncated
(
    const scalar alpha,
    const scalar beta,
    const scalar u
)
{
    const scalar pa = Phi(alpha);
    const scalar p = pa + u*(Phi(beta) - pa);

    scalar x;
    if (p <= 0.5)
    {
        x = PhiInv(p);
    }
    else
    {
        // Same quantile from the upper tail: 1 - p = Q(beta) + (1-u)(...)
        const scalar qb = Q(beta);
        x = -PhiInv(qb + (1 - u)*(Q(alpha) - qb));
    }

    return std::min(std::max(x, alpha), beta);
}


Foam::scalar Foam::standardNormal::truncatedCdf
(
    const scalar alpha,
    const scalar beta,
    const scalar x
)
{
    if (x <= alpha)
    {
        return 0;
    }
    if (x >= beta)
    {
        return 1;
    }
    if (alpha > 0)
    {
        const scalar qa = Q(alpha);
        return (qa - Q(x))/(qa - Q(beta));
    }

    const scalar pa = Phi(alpha);
    return (Phi(x) - pa)/(Phi(beta) - pa);
}


// ************************************************************************* //
