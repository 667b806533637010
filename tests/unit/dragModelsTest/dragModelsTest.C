/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dpmFoam: CFD-DEM on OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dpmFoam, built on OpenFOAM (GPL v3 or later).

Description
    Unit tests of the drag laws (dragModels in libcoupling), without a mesh.

    Each law's coefficient K is compared with the published formula written
    here in its own dimensional form (beta of the two-fluid model, Cd, or
    the normalised force of the paper), so that the library's
    normalisation, Reynolds number and K = 3 pi mu d alpha F are checked
    too (relative tolerance 1e-12: the same arithmetic in another order).
    Spot values computed by hand are checked to the digits quoted.
    Terminal velocities: the force balance m g (1 - rho/rho_p) = K(v) v is
    solved by bisection (relative width 1e-12) and compared with the Stokes
    velocity (1 %) at Re ~ 4e-5, and at Re ~ 1e2 with the solution of the
    law's own Cd(Re) Re^2 = 4/3 Ar, also by bisection (1e-9).
    Uniform beds: Gidaspow's fixed-bed pressure drop is Ergun's equation in
    both formulations, and a suspension settling under Wen-Yu's law with
    the library's pressure force has the same slip in A and B and follows
    Richardson & Zaki's alpha^4.65 (1 %).

\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "BeetstraVanDerHoef.H"
#include "IStringStream.H"
#include "error.H"
#include "mathematicalConstants.H"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace Foam;
using constant::mathematical::pi;

namespace
{

// Gas (air) and particle properties of the tests
constexpr scalar rhoG = 1.2;
constexpr scalar muG = 1.8e-5;
constexpr scalar rhoP = 2500;
constexpr scalar gMag = 9.81;

const std::vector<std::string> allLaws
{
    "SchillerNaumann", "WenYu", "Gidaspow", "DiFelice", "KochHill",
    "BeetstraVanDerHoef"
};

dictionary makeDict(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

autoPtr<dragModel> makeLaw
(
    const std::string& name,
    const dragModel::formulation form = dragModel::formulation::A,
    const std::string& extra = ""
)
{
    return dragModel::New(makeDict("drag " + name + ";" + extra), form);
}

scalar volume(const scalar d)
{
    return pi*d*d*d/6;
}

// Relative comparison
void expectRel
(
    const scalar actual,
    const scalar expected,
    const scalar tol,
    const std::string& what
)
{
    EXPECT_NEAR(actual/expected, 1, tol)
        << what << ": " << actual << " expected " << expected;
}

// Schiller-Naumann Cd of a sphere (Re < 1000), 0.44 above
scalar CdSN(const scalar Re)
{
    return Re < 1000 ? 24/Re*(1 + 0.15*std::pow(Re, 0.687)) : 0.44;
}

// The (Re, alpha) points of the comparisons: Re of the superficial slip
const std::vector<std::pair<scalar, scalar>> points
{
    {0.01, 0.95}, {1, 0.9}, {20, 0.7}, {150, 0.5}, {800, 0.85},
    {3000, 0.99}, {5, 0.4}
};

const scalar dTest = 5e-4;

// Slip speed giving the superficial Re at gas fraction alpha
scalar slipOf(const scalar Re, const scalar alpha)
{
    return Re*muG/(alpha*rhoG*dTest);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Against the formulas * * * * * * * * * * * * * //

TEST(dragLaws, SchillerNaumann)
{
    auto law = makeLaw("SchillerNaumann");
    for (const auto& [Re, alpha] : points)
    {
        const scalar Ur = slipOf(Re, alpha);
        const scalar Rep = rhoG*dTest*Ur/muG;
        // F_d = Cd (pi/8) rho d^2 Ur^2 of the slip velocity
        const scalar Fd = CdSN(Rep)*pi/8*rhoG*sqr(dTest)*sqr(Ur);
        expectRel(law->K(rhoG, muG, dTest, alpha, Ur)*Ur, Fd, 1e-12,
            "SchillerNaumann at Re " + std::to_string(Re));
    }
}


TEST(dragLaws, WenYu)
{
    auto law = makeLaw("WenYu");
    for (const auto& [Re, alpha] : points)
    {
        const scalar Ur = slipOf(Re, alpha);
        const scalar phi = 1 - alpha;
        // Two-fluid beta of Gidaspow (1994), F_d = Vp beta/phi Ur
        const scalar beta =
            0.75*CdSN(Re)*alpha*phi*rhoG*Ur/dTest*std::pow(alpha, -2.65);
        expectRel
        (
            law->K(rhoG, muG, dTest, alpha, Ur),
            volume(dTest)*beta/phi, 1e-12,
            "WenYu at Re " + std::to_string(Re)
        );
    }
}


TEST(dragLaws, GidaspowErgunBelowSwitch)
{
    auto law = makeLaw("Gidaspow");
    for (const scalar alpha : {0.36, 0.5, 0.65, 0.79, 0.799999})
    {
        for (const scalar Re : {0.01, 1.0, 50.0, 2000.0})
        {
            const scalar Ur = slipOf(Re, alpha);
            const scalar phi = 1 - alpha;
            // Ergun: beta = 150 phi^2 mu/(alpha d^2) + 1.75 phi rho Ur/d
            const scalar beta =
                150*sqr(phi)*muG/(alpha*sqr(dTest))
              + 1.75*phi*rhoG*Ur/dTest;
            expectRel
            (
                law->K(rhoG, muG, dTest, alpha, Ur),
                volume(dTest)*beta/phi, 1e-12,
                "Ergun at alpha " + std::to_string(alpha)
            );
        }
    }
}


TEST(dragLaws, GidaspowWenYuAboveSwitchAndJump)
{
    auto law = makeLaw("Gidaspow");
    auto wenYu = makeLaw("WenYu");
    for (const scalar alpha : {0.8, 0.9, 1.0})
    {
        for (const scalar Re : {0.01, 1.0, 50.0, 2000.0})
        {
            EXPECT_EQ(law->F(Re, alpha), wenYu->F(Re, alpha));
        }
    }

    // The documented jump at alpha = 0.8, Re -> 0: 2.604 (Ergun) / 2.258
    EXPECT_NEAR(law->F(1e-16, 0.8 - 1e-12), 30/11.52, 1e-9);
    EXPECT_NEAR(law->F(1e-16, 0.8), std::pow(0.8, -3.65), 1e-9);
    EXPECT_NEAR(law->F(1e-16, 0.8 - 1e-12), 2.6042, 1e-4);
    EXPECT_NEAR(law->F(1e-16, 0.8), 2.2580, 1e-4);
}


TEST(dragLaws, DiFelice)
{
    auto law = makeLaw("DiFelice");
    for (const auto& [Re, alpha] : points)
    {
        const scalar Ur = slipOf(Re, alpha);
        const scalar Cd = sqr(0.63 + 4.8/std::sqrt(Re));
        const scalar chi =
            3.7 - 0.65*std::exp(-sqr(1.5 - std::log10(Re))/2);
        // F_d = Cd rho pi d^2/8 (alpha Ur)^2 alpha^-chi
        const scalar Fd =
            Cd*rhoG*pi*sqr(dTest)/8*sqr(alpha*Ur)*std::pow(alpha, -chi);
        expectRel(law->K(rhoG, muG, dTest, alpha, Ur)*Ur, Fd, 1e-12,
            "DiFelice at Re " + std::to_string(Re));
    }

    // chi at Re = 10^1.5 is 3.05; at the Re = 0 limit 3.7, F = 0.96
    EXPECT_NEAR
    (
        law->F(std::pow(10, 1.5), 0.5)
      /(sqr(0.63*std::pow(10, 0.75) + 4.8)/24),
        std::pow(0.5, -3.05), 1e-12
    );
    EXPECT_NEAR(law->F(0, 1), 0.96, 1e-12);
    EXPECT_NEAR(law->F(0, 0.5), 0.96*std::pow(0.5, -3.7), 1e-12);
}


TEST(dragLaws, KochHill)
{
    auto law = makeLaw("KochHill");
    for (const auto& [Re, alpha] : points)
    {
        const scalar Ur = slipOf(Re, alpha);
        const scalar phi = 1 - alpha;
        const scalar F0 = phi < 0.4
          ? (1 + 3*std::sqrt(phi/2) + 135.0/64*phi*std::log(phi) + 16.14*phi)
           /(1 + 0.681*phi - 8.48*sqr(phi) + 8.16*pow3(phi))
          : 10*phi/pow3(1 - phi);
        const scalar F3 = 0.0673 + 0.212*phi + 0.0232/std::pow(1 - phi, 5);
        // Total force over superficial Stokes drag; drag A = alpha times
        const scalar Ftot = 3*pi*muG*dTest*alpha*Ur*(F0 + F3*Re/2);
        expectRel(law->K(rhoG, muG, dTest, alpha, Ur)*Ur, alpha*Ftot, 1e-12,
            "KochHill at Re " + std::to_string(Re));
    }

    // F0 by hand: 2.8232 at phi = 0.1; the jump at phi = 0.4
    EXPECT_NEAR(law->F(0, 0.9)/0.9, 2.8232, 1e-4);
    EXPECT_NEAR(law->F(0, 0.6 + 1e-12)/0.6, 18.3275, 1e-4);
    EXPECT_NEAR(law->F(0, 0.6)/0.6, 18.5185, 1e-4);
    EXPECT_NEAR(law->F(0, 1), 1, 1e-15);
}


TEST(dragLaws, BeetstraVanDerHoefMonodisperse)
{
    auto law = makeLaw("BeetstraVanDerHoef");
    for (const auto& [Re, alpha] : points)
    {
        const scalar Ur = slipOf(Re, alpha);
        const scalar e = alpha;
        const scalar phi = 1 - e;
        // Beetstra et al. (2007) eq. as in the paper
        const scalar F =
            10*phi/sqr(e) + sqr(e)*(1 + 1.5*std::sqrt(phi))
          + 0.413*Re/(24*sqr(e))
           *(1/e + 3*e*phi + 8.4*std::pow(Re, -0.343))
           /(1 + std::pow(10, 3*phi)*std::pow(Re, -(1 + 4*phi)/2));
        const scalar Fd = 3*pi*muG*dTest*alpha*Ur*F;
        expectRel(law->K(rhoG, muG, dTest, alpha, Ur)*Ur, Fd, 1e-12,
            "Beetstra at Re " + std::to_string(Re));
    }

    // By hand: phi = 0.4, Re -> 0: 10*0.4/0.36 + 0.36*(1 + 1.5 sqrt(0.4))
    EXPECT_NEAR(law->F(0, 0.6), 11.1111 + 0.36*1.94868, 1e-4);
    EXPECT_NEAR(law->F(0, 1), 1, 1e-15);

    // The inertial term's powers as exponentials of one logarithm: the
    // paper's form to round-off from Re 1e-12 to 1e3, and at Re near 0
    // (the exponent limited, no overflow) the Stokes terms alone
    for (const scalar alpha : {0.4, 0.55, 0.7, 0.85, 0.99})
    {
        const scalar phi = 1 - alpha, a2 = sqr(alpha);
        const scalar stokes = 10*phi/a2 + a2*(1 + 1.5*std::sqrt(phi));
        for (scalar Re = 1e-12; Re < 2e3; Re *= 3.7)
        {
            const scalar F =
                stokes
              + 0.413*Re/(24*a2)
               *(1/alpha + 3*alpha*phi + 8.4*std::pow(Re, -0.343))
               /(1 + std::pow(10, 3*phi)*std::pow(Re, -(1 + 4*phi)/2));
            expectRel(law->F(Re, alpha), F, 1e-13,
                "Beetstra at alpha " + std::to_string(alpha) + ", Re "
              + std::to_string(Re));
        }
        for (const scalar Re : {1e-300, 1e-200, 1e-100})
        {
            expectRel(law->F(Re, alpha), stokes, 1e-15,
                "Beetstra at alpha " + std::to_string(alpha) + ", Re "
              + std::to_string(Re));
        }
    }
}


TEST(dragLaws, BeetstraPolydisperse)
{
    auto poly = makeLaw("BeetstraVanDerHoef");
    auto mono = makeLaw
    (
        "BeetstraVanDerHoef", dragModel::formulation::A,
        "BeetstraVanDerHoefCoeffs { polydisperse false; }"
    );

    // y = 1 recovers the monodisperse law
    for (const auto& [Re, alpha] : points)
    {
        EXPECT_NEAR(poly->F(Re, alpha, 1)/mono->F(Re, alpha), 1, 1e-13);
        // The monodisperse law ignores y
        EXPECT_EQ(mono->F(Re, alpha, 2.5), mono->F(Re, alpha, 1));
    }

    // Against Yin & Sundaresan's form, Re of the Sauter mean = Re/y
    for (const scalar y : {0.4, 0.8, 1.6, 3.0})
    {
        for (const auto& [Re, alpha] : points)
        {
            const scalar phi = 1 - alpha;
            const scalar a = 1 - 2.66*phi + 9.096*sqr(phi) - 11.338*pow3(phi);
            const scalar Fi =
                1/alpha
              + (mono->F(Re/y, alpha) - 1/alpha)*(a*y + (1 - a)*sqr(y));
            expectRel(poly->F(Re, alpha, y), Fi, 1e-12,
                "polydisperse y " + std::to_string(y));
        }
    }

    // Dilute Stokes limit: every sphere has its own Stokes drag
    for (const scalar y : {0.25, 0.5, 2.0, 4.0})
    {
        EXPECT_NEAR(poly->F(0, 1, y), 1, 1e-15);
    }

    // Larger particles of a mixture feel more drag per unit diameter
    EXPECT_GT(poly->F(1, 0.6, 2.0), poly->F(1, 0.6, 1.0));
    EXPECT_LT(poly->F(1, 0.6, 0.5), poly->F(1, 0.6, 1.0));
}


TEST(dragLaws, diameterRatios)
{
    // Cell 0: d = 1, 2 (Sauter (1 + 8)/(1 + 4) = 1.8); cell 2: d = 3;
    // cell 1 empty; one particle not located
    const labelList cell({0, 2, 0, -1});
    const scalarList d({1, 3, 2, 5});
    scalarList dS(3), y(4);
    dragModel::diameterRatios(cell, d, 3, dS, y);
    EXPECT_DOUBLE_EQ(dS[0], 1.8);
    EXPECT_EQ(dS[1], 0);
    EXPECT_DOUBLE_EQ(dS[2], 3);
    EXPECT_DOUBLE_EQ(y[0], 1/1.8);
    EXPECT_DOUBLE_EQ(y[1], 1);
    EXPECT_DOUBLE_EQ(y[2], 2/1.8);
    EXPECT_EQ(y[3], 1);
    // The Sauter mean makes sum(x_i/y_i) = 1 (x_i volume fractions)
    EXPECT_NEAR((1*1/y[0] + 8*1/y[2])/9, 1, 1e-15);
}


TEST(dragLaws, documentTable)
{
    // The table of F in doc/coupling.md (3 significant digits)
    const std::vector<std::pair<std::string, std::vector<scalar>>> table
    {
        {"SchillerNaumann",    {3.20, 19.2, 2.02, 10.1, 1.29, 5.35}},
        {"WenYu",              {32.6, 129, 7.42, 29.4, 1.69, 6.68}},
        {"Gidaspow",           {31.9, 92.0, 9.53, 36.3, 1.69, 6.68}},
        {"DiFelice",           {30.0, 90.1, 7.30, 25.4, 1.77, 7.14}},
        {"KochHill",           {38.0, 86.7, 11.2, 24.6, 2.60, 8.29}},
        {"BeetstraVanDerHoef", {37.9, 89.8, 11.8, 30.7, 2.50, 8.55}}
    };
    for (const auto& [name, values] : table)
    {
        auto law = makeLaw(name);
        label k = 0;
        for (const scalar alpha : {0.4, 0.6, 0.9})
        {
            for (const scalar Re : {1.0, 100.0})
            {
                expectRel(law->F(Re, alpha), values[k], 5e-3,
                    name + " table entry " + std::to_string(k));
                ++k;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Limits * * * * * * * * * * * * * * * * * //

TEST(dragLimits, StokesAndSingleParticle)
{
    for (const auto& name : allLaws)
    {
        auto law = makeLaw(name);
        // Cd -> 24/Re (DiFelice: Dallavalle's 23.04/Re) as Re -> 0, alpha 1
        const scalar limit = name == "DiFelice" ? 0.96 : 1.0;
        for (const scalar Re : {1e-6, 1e-8})
        {
            EXPECT_NEAR(law->Cd(Re, 1)*Re/24, limit, 2e-3) << name;
        }
    }

    // At alpha = 1 the crowding laws of Wen-Yu form are Schiller-Naumann
    auto sn = makeLaw("SchillerNaumann");
    for (const std::string name : {"WenYu", "Gidaspow"})
    {
        auto law = makeLaw(name);
        for (const scalar Re : {0.1, 10.0, 500.0, 5000.0})
        {
            EXPECT_NEAR(law->F(Re, 1)/sn->F(Re, 1), 1, 1e-14) << name;
        }
    }

    // Schiller-Naumann: continuity at Re_p = 1000 within 0.4 %
    EXPECT_NEAR(sn->F(1000 - 1e-9, 1)/sn->F(1000, 1), 1, 4e-3);
    // ... and K independent of alpha (no crowding)
    EXPECT_NEAR
    (
        sn->K(rhoG, muG, dTest, 0.6, 0.3)/sn->K(rhoG, muG, dTest, 1, 0.3),
        1, 1e-14
    );
}


TEST(dragLimits, alphaMinLimiting)
{
    auto law = makeLaw("WenYu", dragModel::formulation::A, "alphaMin 0.4;");
    EXPECT_EQ(law->alphaMin(), 0.4);
    EXPECT_EQ(law->K(rhoG, muG, dTest, 0.1, 0.5),
              law->K(rhoG, muG, dTest, 0.4, 0.5));
    EXPECT_EQ(law->K(rhoG, muG, dTest, 1.3, 0.5),
              law->K(rhoG, muG, dTest, 1.0, 0.5));

    // Default 0.3; the Coeffs' alphaMin wins over the coupling dictionary's
    EXPECT_EQ(makeLaw("KochHill")->alphaMin(), dragModel::alphaMinDefault);
    EXPECT_EQ
    (
        makeLaw
        (
            "KochHill", dragModel::formulation::A,
            "alphaMin 0.4; KochHillCoeffs { alphaMin 0.35; }"
        )->alphaMin(),
        0.35
    );

    // The batch counts the gas fractions raised to alphaMin (not those
    // capped at 1)
    const scalarList d(5, dTest), Ur(5, 0.5);
    const scalarList alpha({0.2, 0.5, 1.01, 1.0, 0.39});
    scalarList K(5);
    EXPECT_EQ(law->K(rhoG, muG, d, alpha, Ur, scalarList(), K), 2);
    EXPECT_EQ(K[0], law->K(rhoG, muG, dTest, 0.4, 0.5));
    EXPECT_EQ(K[2], law->K(rhoG, muG, dTest, 1.0, 0.5));
}


TEST(dragLimits, formulationB)
{
    EXPECT_TRUE(dragModel::formulationNames["A"] == dragModel::formulation::A);
    EXPECT_TRUE(dragModel::formulationNames["B"] == dragModel::formulation::B);
    EXPECT_EQ(makeLaw("WenYu", dragModel::formulation::B)->form(),
              dragModel::formulation::B);

    for (const auto& name : allLaws)
    {
        auto A = makeLaw(name, dragModel::formulation::A);
        auto B = makeLaw(name, dragModel::formulation::B);
        for (const auto& [Re, alpha] : points)
        {
            const scalar Ur = slipOf(Re, alpha);
            const scalar KA = A->K(rhoG, muG, dTest, alpha, Ur, 1.3);
            const scalar KB = B->K(rhoG, muG, dTest, alpha, Ur, 1.3);
            EXPECT_NEAR(KB*A->limitAlpha(alpha)/KA, 1, 1e-14) << name;
        }

        // Pressure force: -Vp grad p (A), buoyancy -rho Vp g only (B)
        const vector gradp(1, 2, -11.7), g(0, 0, -9.81);
        const scalar Vp = volume(dTest);
        const vector FA = A->pressureForce(Vp, gradp, rhoG, g);
        const vector FB = B->pressureForce(Vp, gradp, rhoG, g);
        for (direction c = 0; c < 3; ++c)
        {
            EXPECT_DOUBLE_EQ(FA[c], -Vp*gradp[c]);
            EXPECT_DOUBLE_EQ(FB[c], -rhoG*Vp*g[c]);
        }
    }
}


TEST(dragLimits, batchEqualsSingle)
{
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<scalar> u(0, 1);
    const label n = 1000;
    scalarList d(n), alpha(n), Ur(n), y(n), K(n);
    for (label i = 0; i < n; ++i)
    {
        d[i] = 1e-4 + 2e-3*u(gen);
        alpha[i] = 0.2 + 0.85*u(gen);
        Ur[i] = 3*u(gen);
        y[i] = 0.3 + 2*u(gen);
    }
    for (const auto& name : allLaws)
    {
        for (const auto form : {dragModel::formulation::A, dragModel::formulation::B})
        {
            auto law = makeLaw(name, form);
            law->K(rhoG, muG, d, alpha, Ur, y, K);
            for (label i = 0; i < n; ++i)
            {
                EXPECT_EQ(K[i], law->K(rhoG, muG, d[i], alpha[i], Ur[i], y[i]))
                    << name << " particle " << i;
            }
            // Empty y: monodisperse
            law->K(rhoG, muG, d, alpha, Ur, scalarList(), K);
            EXPECT_EQ(K[5], law->K(rhoG, muG, d[5], alpha[5], Ur[5], 1));
        }
    }
}


// * * * * * * * * * * * * * * Terminal velocity * * * * * * * * * * * * * * //

namespace
{

// Root of f (increasing) in [lo, hi] by bisection to relative width tol
scalar bisect
(
    const std::function<scalar(scalar)>& f,
    scalar lo,
    scalar hi,
    const scalar tol
)
{
    while (hi - lo > tol*hi)
    {
        const scalar mid = 0.5*(lo + hi);
        (f(mid) > 0 ? hi : lo) = mid;
    }
    return 0.5*(lo + hi);
}

// Terminal velocity from the force balance with the law's K at alpha = 1
scalar terminalVelocity(const dragModel& law, const scalar d)
{
    const scalar W = volume(d)*(rhoP - rhoG)*gMag;
    return bisect
    (
        [&](scalar v) { return law.K(rhoG, muG, d, 1, v)*v - W; },
        0, 100, 1e-12
    );
}

// Single-sphere Cd(Re) of each law at alpha = 1, from its paper
scalar CdOfLaw(const std::string& name, const scalar Re)
{
    if (name == "DiFelice")
    {
        return sqr(0.63 + 4.8/std::sqrt(Re));
    }
    if (name == "KochHill")
    {
        // phi = 0: F0 = 1, F3 = 0.0673 + 0.0232
        return 24/Re*(1 + 0.0905*Re/2);
    }
    if (name == "BeetstraVanDerHoef")
    {
        return 24/Re
           *(
                1 + 0.413*Re/24*(1 + 8.4*std::pow(Re, -0.343))
               /(1 + std::pow(Re, -0.5))
            );
    }
    return CdSN(Re);
}

} // End anonymous namespace


TEST(dragTerminalVelocity, StokesLimit)
{
    const scalar d = 2e-6;
    const scalar vStokes = (rhoP - rhoG)*gMag*sqr(d)/(18*muG);
    for (const auto& name : allLaws)
    {
        auto law = makeLaw(name);
        const scalar v = terminalVelocity(*law, d);
        const scalar Re = rhoG*d*v/muG;
        EXPECT_LT(Re, 1e-4) << name;
        // DiFelice's Stokes limit is 0.96 times Stokes' drag
        const scalar expected = name == "DiFelice" ? vStokes/0.96 : vStokes;
        EXPECT_NEAR(v/expected, 1, 0.01) << name << ": v " << v;
    }
}


TEST(dragTerminalVelocity, ModerateReCdBalance)
{
    // 1 mm glass bead in air: Ar = rho (rho_p - rho) g d^3/mu^2 = 9.08e4
    const scalar d = 1e-3;
    const scalar Ar = rhoG*(rhoP - rhoG)*gMag*pow3(d)/sqr(muG);
    for (const auto& name : allLaws)
    {
        auto law = makeLaw(name);
        const scalar v = terminalVelocity(*law, d);
        // Direct balance Cd(Re) Re^2 = 4/3 Ar
        const scalar Re = bisect
        (
            [&](scalar r) { return CdOfLaw(name, r)*sqr(r) - 4*Ar/3; },
            1e-3, 1e4, 1e-12
        );
        EXPECT_GT(Re, 50) << name;
        EXPECT_LT(Re, 1000) << name;
        EXPECT_NEAR(v/(Re*muG/(rhoG*d)), 1, 1e-9) << name;
    }
}


// * * * * * * * * * * * * * Uniform beds, A and B * * * * * * * * * * * * * //

TEST(dragUniformBed, fixedBedPressureDropIsErgun)
{
    // Fixed uniform bed, superficial velocity U: the gas momentum balance
    // is -alpha dp/dz = n K_A U/alpha (A) or -dp/dz = n K_B U/alpha (B),
    // n = phi/Vp; Gidaspow below 0.8 must give Ergun's equation
    const scalar alpha = 0.42, phi = 1 - alpha, d = 1e-3;
    for (const auto form : {dragModel::formulation::A, dragModel::formulation::B})
    {
        auto law = makeLaw("Gidaspow", form);
        for (const scalar U : {0.05, 0.3, 1.2})
        {
            const scalar Ur = U/alpha;
            const scalar f = phi/volume(d)*law->K(rhoG, muG, d, alpha, Ur)*Ur;
            const scalar dpdz =
                form == dragModel::formulation::A ? f/alpha : f;
            const scalar ergun =
                150*sqr(phi)*muG*U/(pow3(alpha)*sqr(d))
              + 1.75*phi*rhoG*sqr(U)/(pow3(alpha)*d);
            expectRel(dpdz, ergun, 1e-12, "Ergun at U " + std::to_string(U));
        }
    }
}


TEST(dragUniformBed, denseStokesLimitIsCarmanKozeny)
{
    // Creeping flow through a fixed bed: the lattice-Boltzmann laws tend to
    // Carman-Kozeny, -dp/dz = 180 mu U phi^2/(alpha^3 d^2): KochHill's F0
    // is that law for phi >= 0.4; Beetstra's adds its 1 + 1.5 sqrt(phi)
    // Stokes term, 6.3, 2.6 and 0.9 % more at phi = 0.4, 0.5, 0.6
    const scalar d = 1e-3, U = 1e-6;
    auto kh = makeLaw("KochHill");
    auto bvk = makeLaw("BeetstraVanDerHoef");
    for (const scalar phi : {0.4, 0.5, 0.6})
    {
        const scalar alpha = 1 - phi, Ur = U/alpha;
        const scalar ck = 180*muG*U*sqr(phi)/(pow3(alpha)*sqr(d));
        const scalar n = phi/volume(d);
        expectRel(n*kh->K(rhoG, muG, d, alpha, Ur)*Ur/alpha, ck, 1e-4,
            "KochHill at phi " + std::to_string(phi));
        expectRel(n*bvk->K(rhoG, muG, d, alpha, Ur)*Ur/alpha, ck, 0.065,
            "Beetstra at phi " + std::to_string(phi));
    }
}


TEST(dragUniformBed, settlingIsRichardsonZaki)
{
    // Homogeneous suspension at rest on average: the pressure gradient
    // carries the mixture weight, grad p = (phi rho_p + alpha rho) g. The
    // particle balance with the library's pressure force gives the same
    // slip in A and B, and Wen-Yu's law the Richardson-Zaki settling
    // U = v_Stokes alpha^4.65 in the viscous regime (1 %)
    const scalar d = 2e-6;
    const vector g(0, 0, -gMag);
    const scalar vStokes = (rhoP - rhoG)*gMag*sqr(d)/(18*muG);
    for (const scalar alpha : {0.5, 0.7, 0.9})
    {
        const vector gradp = ((1 - alpha)*rhoP + alpha*rhoG)*g;
        scalar UrOf[2];
        for (const auto form : {dragModel::formulation::A, dragModel::formulation::B})
        {
            auto law = makeLaw("WenYu", form);
            const scalar Vp = volume(d);
            const scalar Fp = law->pressureForce(Vp, gradp, rhoG, g).z();
            // Upward drag of the gas, K Ur, balances weight less Fp
            const scalar Ur = bisect
            (
                [&](scalar v)
                {
                    return law->K(rhoG, muG, d, alpha, v)*v + Fp
                      - rhoP*Vp*gMag;
                },
                0, 1, 1e-13
            );
            UrOf[form == dragModel::formulation::A ? 0 : 1] = Ur;
            EXPECT_NEAR(alpha*Ur/(vStokes*std::pow(alpha, 4.65)), 1, 0.01)
                << "alpha " << alpha;
        }
        EXPECT_NEAR(UrOf[0]/UrOf[1], 1, 1e-9) << "alpha " << alpha;
    }
}


// * * * * * * * * * * * * * * * * Bad input * * * * * * * * * * * * * * * * //

namespace
{

// The selection must throw an error whose message names the keyword
void expectFatal(const std::string& dictText, const std::string& keyword)
{
    try
    {
        dragModel::New(makeDict(dictText), dragModel::formulation::A);
        ADD_FAILURE() << "no error for: " << dictText;
    }
    catch (const Foam::error& err)
    {
        EXPECT_NE(err.message().find(keyword), std::string::npos)
            << "message '" << err.message() << "' does not name '"
            << keyword << "'";
    }
}

} // End anonymous namespace


TEST(dragBadInput, unknownLaw)
{
    expectFatal("drag Stokes;", "drag");
    expectFatal("drag Stokes;", "Stokes");
    expectFatal("dragModel Ergun;", "dragModel");
    expectFatal("alphaMin 0.3;", "drag");
    expectFatal("drag WenYu; dragModel WenYu;", "dragModel");
}


TEST(dragBadInput, alphaMinRange)
{
    for (const std::string v : {"0", "1", "-0.2", "1.5"})
    {
        expectFatal("drag WenYu; alphaMin " + v + ";", "alphaMin");
        expectFatal
        (
            "drag KochHill; KochHillCoeffs { alphaMin " + v + "; }",
            "alphaMin"
        );
    }
    EXPECT_NO_THROW
    (
        dragModel::New
        (
            makeDict("drag DiFelice; alphaMin 0.05;"),
            dragModel::formulation::A
        )
    );
}


int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
