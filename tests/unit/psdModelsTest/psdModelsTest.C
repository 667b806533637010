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
    Unit tests of the particle size distributions (libpsdModels).

    Every distribution is sampled 1e5 times with a fixed seed; the sample
    mean and standard deviation must lie within three standard errors of
    the analytic moments, computed here from closed forms independent of the
    library (SE of the mean s/sqrt(n); SE of the standard deviation
    sqrt(m4 - s^4)/(2 s sqrt(n)), which is s/sqrt(2n) for a normal sample),
    and the Kolmogorov-Smirnov statistic against the analytic CDF must be
    below the 1 % critical value 1.63/sqrt(n).

\*---------------------------------------------------------------------------*/

#include "psdModel.H"
#include "fromFile.H"
#include "logNormal.H"
#include "standardNormal.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include "error.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * * //

namespace
{

constexpr label nSamples = 100000;

dictionary makeDict(const std::string& s)
{
    return dictionary(IStringStream(s)());
}

autoPtr<psdModel> makeModel(const std::string& s)
{
    return psdModel::New(makeDict(s));
}

std::vector<double> draw(const psdModel& model, const unsigned seed = 1234)
{
    std::mt19937_64 gen(seed);
    std::vector<double> x(nSamples);
    for (double& xi : x)
    {
        xi = model.sample(gen);
    }
    return x;
}

// Independent closed forms of the standard normal
double phi(const double x)
{
    return std::exp(-0.5*x*x)/std::sqrt(2*M_PI);
}

double Phi(const double x)
{
    return 0.5*std::erfc(-x/std::sqrt(2.0));
}

struct Moments
{
    double mean;
    double stdDev;
    double massMean;
};

// Sample moments vs analytic ones: three standard errors
void expectSampleMoments(const std::vector<double>& x, const Moments& exact)
{
    const double n = x.size();
    double mean = 0;
    for (const double xi : x)
    {
        mean += xi;
    }
    mean /= n;

    double m2 = 0, m4 = 0;
    for (const double xi : x)
    {
        const double e = (xi - mean)*(xi - mean);
        m2 += e;
        m4 += e*e;
    }
    m2 /= n;
    m4 /= n;
    const double s = std::sqrt(m2);

    EXPECT_NEAR(mean, exact.mean, 3*s/std::sqrt(n)) << "sample mean";
    EXPECT_NEAR
    (
        s,
        exact.stdDev,
        3*std::sqrt(m4 - m2*m2)/(2*s*std::sqrt(n))
    ) << "sample standard deviation";
}

// Model moments vs analytic ones (quadrature accuracy)
void expectModelMoments
(
    const psdModel& model,
    const Moments& exact,
    const double relTol = 1e-8
)
{
    EXPECT_NEAR(model.numberMean(), exact.mean, relTol*exact.mean);
    EXPECT_NEAR(model.numberStdDev(), exact.stdDev, relTol*exact.mean);
    EXPECT_NEAR(model.massMean(), exact.massMean, relTol*exact.massMean);
}

// Kolmogorov-Smirnov statistic of a sample against a CDF
double ksStatistic
(
    std::vector<double> x,
    const std::function<double(double)>& F
)
{
    std::sort(x.begin(), x.end());
    const double n = x.size();
    double D = 0;
    for (size_t i = 0; i < x.size(); ++i)
    {
        const double Fi = F(x[i]);
        D = std::max(D, std::max(Fi - i/n, (i + 1)/n - Fi));
    }
    return D;
}

const double ksCritical = 1.63/std::sqrt(double(nSamples));

void expectKS
(
    const psdModel& model,
    const std::vector<double>& x,
    const std::function<double(double)>& exactCdf
)
{
    EXPECT_LT(ksStatistic(x, exactCdf), ksCritical) << "KS vs closed form";
    EXPECT_LT
    (
        ksStatistic(x, [&](double d){ return model.cdf(d); }),
        ksCritical
    ) << "KS vs model cdf";
}

// Samples within the bounds
void expectInBounds(const psdModel& model, const std::vector<double>& x)
{
    const auto mm = std::minmax_element(x.begin(), x.end());
    EXPECT_GE(*mm.first, model.minDiameter());
    EXPECT_LE(*mm.second, model.maxDiameter());
}

// Truncated normal of d on [a, b], closed form
Moments truncNormalMoments(double mu, double s, double a, double b)
{
    const double al = (a - mu)/s, be = (b - mu)/s;
    const double Z = Phi(be) - Phi(al);
    const double r = (phi(al) - phi(be))/Z;
    const double mean = mu + s*r;
    const double var = s*s*(1 + (al*phi(al) - be*phi(be))/Z - r*r);

    // Raw moments E[d^k] by the recursion of the truncated normal:
    // E[x^k] = (k-1) E[x^(k-2)] + (al^(k-1) phi(al) - be^(k-1) phi(be))/Z
    double ex[5];
    ex[0] = 1;
    ex[1] = r;
    for (int k = 2; k <= 4; ++k)
    {
        ex[k] = (k - 1)*ex[k - 2]
          + (std::pow(al, k - 1)*phi(al) - std::pow(be, k - 1)*phi(be))/Z;
    }
    // d = mu + s x
    auto raw = [&](int k)
    {
        double sum = 0;
        double binom = 1;
        for (int j = 0; j <= k; ++j)
        {
            sum += binom*std::pow(mu, k - j)*std::pow(s, j)*ex[j];
            binom = binom*(k - j)/(j + 1);
        }
        return sum;
    };

    return {mean, std::sqrt(var), raw(4)/raw(3)};
}

double truncNormalCdf(double mu, double s, double a, double b, double d)
{
    if (d <= a) return 0;
    if (d >= b) return 1;
    return (Phi((d - mu)/s) - Phi((a - mu)/s))
        /(Phi((b - mu)/s) - Phi((a - mu)/s));
}

// Truncated log-normal on [a, b], closed form
Moments truncLogNormalMoments(double mu, double s, double a, double b)
{
    const double al = (std::log(a) - mu)/s, be = (std::log(b) - mu)/s;
    const double Z = Phi(be) - Phi(al);
    auto raw = [&](int k)
    {
        return std::exp(k*mu + 0.5*k*k*s*s)
            *(Phi(be - k*s) - Phi(al - k*s))/Z;
    };
    const double m = raw(1);
    return {m, std::sqrt(raw(2) - m*m), raw(4)/raw(3)};
}

double truncLogNormalCdf(double mu, double s, double a, double b, double d)
{
    if (d <= a) return 0;
    if (d >= b) return 1;
    return truncNormalCdf(mu, s, std::log(a), std::log(b), std::log(d));
}

// Piecewise-linear CDF through (d_i, F_i) (F normalised)
struct PiecewiseCdf
{
    std::vector<double> d, F;

    double operator()(double x) const
    {
        if (x <= d.front()) return 0;
        if (x >= d.back()) return 1;
        size_t j = 1;
        while (d[j] < x) ++j;
        return F[j - 1] + (F[j] - F[j - 1])*(x - d[j - 1])/(d[j] - d[j - 1]);
    }

    Moments moments() const
    {
        auto raw = [&](int k)
        {
            double sum = 0;
            for (size_t i = 0; i + 1 < d.size(); ++i)
            {
                sum += (F[i + 1] - F[i])
                    *(std::pow(d[i + 1], k + 1) - std::pow(d[i], k + 1))
                    /((k + 1)*(d[i + 1] - d[i]));
            }
            return sum;
        };
        const double m = raw(1);
        return {m, std::sqrt(raw(2) - m*m), raw(4)/raw(3)};
    }
};

// Number distribution of a distribution uniform by mass on [a, b]
struct MassUniform
{
    double a, b;

    double C() const { return 2/(1/(a*a) - 1/(b*b)); }

    double operator()(double d) const
    {
        if (d <= a) return 0;
        if (d >= b) return 1;
        return (1/(a*a) - 1/(d*d))/(1/(a*a) - 1/(b*b));
    }

    Moments moments() const
    {
        const double m = C()*(1/a - 1/b);
        const double e2 = C()*std::log(b/a);
        return {m, std::sqrt(e2 - m*m), 0.5*(a + b)};
    }
};

// Temporary directory of the test files
class TempDir
{
    fileName dir_;

public:

    TempDir()
    :
        dir_("/tmp/psdModelsTest_" + Foam::name(pid()))
    {
        mkDir(dir_);
    }

    ~TempDir()
    {
        rmDir(dir_);
    }

    fileName write(const word& name, const std::string& text) const
    {
        const fileName f(dir_/name);
        std::ofstream os(f);
        os << text;
        return f;
    }
};

const TempDir& testDir()
{
    static TempDir dir;
    return dir;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Selection * * * * * * * * * * * * * * * * //

TEST(psdModel, selectsEveryModel)
{
    const wordList types
    ({"fixed", "uniform", "normal", "logNormal", "tabulated", "fromFile"});
    for (const word& t : types)
    {
        EXPECT_TRUE(psdModel::dictionaryConstructorTablePtr_->found(t)) << t;
    }
}


TEST(psdModel, reproducibleFromSeed)
{
    const auto model = makeModel
    (
        "type uniform; minDiameter 1; maxDiameter 2;"
    );

    // The 10000th output of a default-seeded mt19937_64 is specified by
    // the C++ standard; sample() must use it through 53 bits only
    std::mt19937_64 gen;
    gen.discard(9999);
    const double u = ((9981545732273789042ull >> 11) + 0.5)*0x1.0p-53;
    EXPECT_DOUBLE_EQ(model->sample(gen), 1 + u);

    std::mt19937_64 g1(7), g2(7);
    const auto normal = makeModel
    (
        "type normal; mean 1.5e-3; standardDeviation 2e-4;"
        "minDiameter 1e-3; maxDiameter 2e-3;"
    );
    for (int i = 0; i < 100; ++i)
    {
        EXPECT_EQ(normal->sample(g1), normal->sample(g2));
    }
}


TEST(standardNormal, inverseCdfRoundTrip)
{
    // The library evaluates PhiInv only for p <= 0.5 (upper tail by symmetry)
    for (double x = -8; x <= 3; x += 0.25)
    {
        const double p = Phi(x);
        EXPECT_NEAR(standardNormal::PhiInv(p), x, 1e-9*(1 + std::abs(x)))
            << "x = " << x;
    }
    // Interval far in the upper tail
    const double d = standardNormal::sampleTruncated(6, 7, 0.5);
    EXPECT_GT(d, 6);
    EXPECT_LT(d, 7);
    EXPECT_NEAR(standardNormal::truncatedCdf(6, 7, d), 0.5, 1e-9);
}


// * * * * * * * * * * * * * * * * * Models * * * * * * * * * * * * * * * * //

TEST(psdModel, fixed)
{
    const auto model = makeModel("type fixed; diameter 2e-3;");
    EXPECT_EQ(model->minDiameter(), 2e-3);
    EXPECT_EQ(model->maxDiameter(), 2e-3);
    EXPECT_EQ(model->numberMean(), 2e-3);
    EXPECT_EQ(model->numberStdDev(), 0);
    EXPECT_EQ(model->massMean(), 2e-3);
    EXPECT_EQ(model->cdf(1.999e-3), 0);
    EXPECT_EQ(model->cdf(2e-3), 1);

    std::mt19937_64 gen(3);
    for (int i = 0; i < 1000; ++i)
    {
        EXPECT_EQ(model->sample(gen), 2e-3);
    }
}


TEST(psdModel, uniform)
{
    const double a = 1e-3, b = 3e-3;
    const auto model = makeModel
    (
        "type uniform; minDiameter 1e-3; maxDiameter 3e-3;"
    );
    const Moments exact
    {
        0.5*(a + b),
        (b - a)/std::sqrt(12.0),
        (std::pow(b, 5) - std::pow(a, 5))/5
       /((std::pow(b, 4) - std::pow(a, 4))/4)
    };
    expectModelMoments(*model, exact);

    const auto x = draw(*model);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact);
    expectKS(*model, x, [&](double d)
    {
        return std::min(std::max((d - a)/(b - a), 0.0), 1.0);
    });
}


TEST(psdModel, normalSymmetric)
{
    const double mu = 1.5e-3, s = 2e-4, a = 1.1e-3, b = 1.9e-3;
    const auto model = makeModel
    (
        "type normal; mean 1.5e-3; standardDeviation 2e-4;"
        "minDiameter 1.1e-3; maxDiameter 1.9e-3; basis number;"
    );
    const Moments exact = truncNormalMoments(mu, s, a, b);
    expectModelMoments(*model, exact);

    const auto x = draw(*model);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact);
    expectKS(*model, x, [&](double d){ return truncNormalCdf(mu, s, a, b, d); });
}


TEST(psdModel, normalAsymmetricTruncation)
{
    // Truncation at -0.5 sigma and +3 sigma shifts the mean noticeably
    const double mu = 1e-3, s = 4e-4, a = 0.8e-3, b = 2.2e-3;
    const auto model = makeModel
    (
        "type normal; mean 1e-3; standardDeviation 4e-4;"
        "minDiameter 0.8e-3; maxDiameter 2.2e-3;"
    );
    const Moments exact = truncNormalMoments(mu, s, a, b);
    EXPECT_GT(exact.mean - mu, 0.2*s);
    expectModelMoments(*model, exact);

    const auto x = draw(*model, 99);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact);
    expectKS(*model, x, [&](double d){ return truncNormalCdf(mu, s, a, b, d); });
}


TEST(psdModel, logNormalFromLogParameters)
{
    const double mu = std::log(1e-4), s = 0.4, a = 5e-5, b = 3e-4;
    const auto model = makeModel
    (
        "type logNormal; muLn " + std::to_string(mu) + "; sigmaLn 0.4;"
        "minDiameter 5e-5; maxDiameter 3e-4;"
    );
    const double muUsed = std::stod(std::to_string(mu));
    const Moments exact = truncLogNormalMoments(muUsed, s, a, b);
    expectModelMoments(*model, exact);

    const auto x = draw(*model);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact);
    expectKS(*model, x, [&](double d)
    {
        return truncLogNormalCdf(muUsed, s, a, b, d);
    });
}


TEST(psdModel, logNormalFromArithmeticMoments)
{
    // m = 1e-4, s = 5e-5: sigmaLn^2 = ln(1.25), muLn = ln(m) - sigmaLn^2/2
    const double m = 1e-4, sd = 5e-5, a = 2e-5, b = 1e-3;
    const double sLn = std::sqrt(std::log(1 + (sd/m)*(sd/m)));
    const double muLn = std::log(m) - 0.5*sLn*sLn;

    const auto model = makeModel
    (
        "type logNormal; mean 1e-4; standardDeviation 5e-5;"
        "minDiameter 2e-5; maxDiameter 1e-3;"
    );
    const auto& ln = dynamic_cast<const psdModels::logNormal&>(*model);
    EXPECT_NEAR(ln.sigmaLn(), sLn, 1e-14);
    EXPECT_NEAR(ln.muLn(), muLn, 1e-12);

    // Nearly untruncated: moments close to the given ones
    const Moments exact = truncLogNormalMoments(muLn, sLn, a, b);
    EXPECT_NEAR(exact.mean, m, 1e-3*m);
    EXPECT_NEAR(exact.stdDev, sd, 2e-2*sd);
    expectModelMoments(*model, exact);

    const auto x = draw(*model, 5);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact);
    expectKS(*model, x, [&](double d)
    {
        return truncLogNormalCdf(muLn, sLn, a, b, d);
    });
}


TEST(psdModel, tabulatedCdf)
{
    const PiecewiseCdf exact{{1e-3, 1.5e-3, 2e-3, 3e-3}, {0, 0.2, 0.7, 1}};
    // Percentages with comments, blank lines and commas: normalised
    const fileName f = testDir().write
    (
        "cdf.dat",
        "# d [m]  cumulative %\n\n1e-3 0\n1.5e-3, 20\n  # comment\n"
        "2e-3\t70\n3e-3 100"
    );
    const auto model = makeModel
    (
        "type tabulated; tableType cdf; file \"" + f + "\";"
    );
    EXPECT_EQ(model->minDiameter(), 1e-3);
    EXPECT_EQ(model->maxDiameter(), 3e-3);

    for (double d = 0.9e-3; d < 3.1e-3; d += 0.05e-3)
    {
        EXPECT_NEAR(model->cdf(d), exact(d), 1e-14) << "d = " << d;
    }
    expectModelMoments(*model, exact.moments(), 1e-10);

    const auto x = draw(*model);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact.moments());
    expectKS(*model, x, exact);
}


TEST(psdModel, tabulatedPdf)
{
    // Trapezoids: increments 2, 3, 1 -> F = (0, 2, 5, 6)/6
    const PiecewiseCdf exact
    {
        {1e-3, 2e-3, 4e-3, 5e-3}, {0, 2.0/6, 5.0/6, 1}
    };
    const fileName f = testDir().write
    (
        "pdf.dat",
        "1e-3 1000\n2e-3 3000\n4e-3 0\n5e-3 2000\n"
    );
    const auto model = makeModel
    (
        "type tabulated; tableType pdf; file \"" + f + "\";"
    );
    for (double d = 1e-3; d <= 5e-3; d += 0.1e-3)
    {
        EXPECT_NEAR(model->cdf(d), exact(d), 1e-14) << "d = " << d;
    }
    expectModelMoments(*model, exact.moments(), 1e-10);

    const auto x = draw(*model);
    expectSampleMoments(x, exact.moments());
    expectKS(*model, x, exact);
}


TEST(psdModel, fromFileNumber)
{
    const fileName f = testDir().write
    (
        "particles.csv",
        "id, diameter, velocity\n# measured\n0, 1e-3, 5\n1, 2e-3, 5\n"
        "2, 4e-3, 5\n3, 2e-3, 5\n"
    );
    const std::vector<double> list{1e-3, 2e-3, 4e-3, 2e-3};

    for
    (
        const std::string col
      : {"column diameter;", "column \"diameter\";", "column 1; header true;"}
    )
    {
        const auto model = makeModel
        (
            "type fromFile; file \"" + f + "\";" + col
        );
        const auto& ff = dynamic_cast<const psdModels::fromFile&>(*model);
        ASSERT_EQ(ff.diameters().size(), 4) << col;
        for (label i = 0; i < 4; ++i)
        {
            EXPECT_EQ(ff.diameters()[i], list[i]);
        }
        EXPECT_EQ(model->minDiameter(), 1e-3);
        EXPECT_EQ(model->maxDiameter(), 4e-3);
        EXPECT_DOUBLE_EQ(model->numberMean(), 2.25e-3);
        EXPECT_DOUBLE_EQ
        (
            model->numberStdDev(),
            std::sqrt((1.5625 + 0.0625*2 + 3.0625)/4)*1e-3
        );
        EXPECT_DOUBLE_EQ(model->massMean(), (1 + 32 + 256)/(1.0 + 16 + 64)*1e-3);
        EXPECT_EQ(model->cdf(0.5e-3), 0);
        EXPECT_EQ(model->cdf(1e-3), 0.25);
        EXPECT_EQ(model->cdf(3e-3), 0.75);
        EXPECT_EQ(model->cdf(4e-3), 1);
    }

    const auto model = makeModel
    (
        "type fromFile; file \"" + f + "\"; column diameter;"
    );
    const auto x = draw(*model);
    const double n = x.size();
    for (const double d : {1e-3, 2e-3, 4e-3})
    {
        const double p = (d == 2e-3) ? 0.5 : 0.25;
        const double k = std::count(x.begin(), x.end(), d);
        EXPECT_NEAR(k/n, p, 4*std::sqrt(p*(1 - p)/n)) << "d = " << d;
    }
}


TEST(psdModel, fromFileMassAndNoHeader)
{
    const fileName f = testDir().write("plain.csv", "1e-3;7\n2e-3;7\n");
    const auto model = makeModel
    (
        "type fromFile; file \"" + f + "\"; column 0; separator \";\";"
        "basis mass;"
    );
    // Number weights 1 : 1/8
    const double w1 = 1/(1 + 0.125);
    EXPECT_NEAR(model->cdf(1.5e-3), w1, 1e-14);
    EXPECT_NEAR(model->numberMean(), w1*1e-3 + (1 - w1)*2e-3, 1e-16);

    const auto x = draw(*model);
    const double k = std::count(x.begin(), x.end(), 1e-3);
    EXPECT_NEAR(k/x.size(), w1, 4*std::sqrt(w1*(1 - w1)/x.size()));
}


// * * * * * * * * * * * * * * * Mass basis * * * * * * * * * * * * * * * * //

TEST(psdModel, massUniformToNumber)
{
    const MassUniform exact{1e-3, 4e-3};
    const auto model = makeModel
    (
        "type uniform; minDiameter 1e-3; maxDiameter 4e-3; basis mass;"
    );
    EXPECT_EQ(model->distributionBasis(), psdModel::basis::mass);

    for (double d = 1e-3; d <= 4e-3; d += 0.1e-3)
    {
        EXPECT_NEAR(model->cdf(d), exact(d), 1e-6) << "d = " << d;
    }
    expectModelMoments(*model, exact.moments());

    const auto x = draw(*model);
    expectInBounds(*model, x);
    expectSampleMoments(x, exact.moments());
    expectKS(*model, x, exact);
}


TEST(psdModel, massTabulatedToNumber)
{
    // Linear mass CDF with an interior node: uniform by mass on [a, b]
    const MassUniform exact{1e-3, 4e-3};
    const fileName f = testDir().write
    (
        "massCdf.dat",
        "1e-3 0\n2.5e-3 0.5\n4e-3 1\n"
    );
    const auto model = makeModel
    (
        "type tabulated; tableType cdf; basis mass; file \"" + f + "\";"
    );
    for (double d = 1e-3; d <= 4e-3; d += 0.1e-3)
    {
        EXPECT_NEAR(model->cdf(d), exact(d), 1e-6) << "d = " << d;
    }
    expectModelMoments(*model, exact.moments());

    const auto x = draw(*model, 11);
    expectSampleMoments(x, exact.moments());
    expectKS(*model, x, exact);
}


TEST(psdModel, massLogNormalIsShiftedLogNormal)
{
    // f_m/d^3 of a log-normal (mu, s) is a log-normal (mu - 3 s^2, s)
    const double mu = std::log(2e-4), s = 0.3, a = 1e-4, b = 6e-4;
    const double muN = mu - 3*s*s;
    const auto model = makeModel
    (
        "type logNormal; muLn " + std::to_string(mu) + "; sigmaLn 0.3;"
        "minDiameter 1e-4; maxDiameter 6e-4; basis mass;"
    );
    const double muNUsed = std::stod(std::to_string(mu)) - 3*s*s;
    const Moments exact = truncLogNormalMoments(muNUsed, s, a, b);
    EXPECT_LT(exact.mean, 0.9*std::exp(mu + 0.5*s*s));
    expectModelMoments(*model, exact);

    for (double d = a; d <= b; d += 0.1e-4)
    {
        EXPECT_NEAR
        (
            model->cdf(d),
            truncLogNormalCdf(muNUsed, s, a, b, d),
            1e-6
        ) << "d = " << d;
    }

    const auto x = draw(*model);
    expectSampleMoments(x, exact);
    expectKS(*model, x, [&](double d)
    {
        return truncLogNormalCdf(muN, s, a, b, d);
    });
}


// * * * * * * * * * * * * * * * * Bad input * * * * * * * * * * * * * * * * //

namespace
{

// The construction must throw an error whose message names the keyword
void expectFatal(const std::string& dictText, const std::string& keyword)
{
    try
    {
        makeModel(dictText);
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


TEST(psdModelBadInput, bounds)
{
    expectFatal("type uniform; minDiameter 2e-3; maxDiameter 1e-3;", "minDiameter");
    expectFatal("type uniform; minDiameter 1e-3; maxDiameter 1e-3;", "maxDiameter");
    expectFatal("type uniform; minDiameter 0; maxDiameter 1e-3;", "minDiameter");
    expectFatal
    (
        "type normal; mean 1.5e-3; standardDeviation 1e-4;"
        "minDiameter 2e-3; maxDiameter 1e-3;",
        "minDiameter"
    );
    expectFatal("type fixed; diameter -1e-3;", "diameter");
}


TEST(psdModelBadInput, standardDeviation)
{
    expectFatal
    (
        "type normal; mean 1.5e-3; standardDeviation 0;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "standardDeviation"
    );
    expectFatal
    (
        "type normal; mean 1.5e-3; standardDeviation -1e-4;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "standardDeviation"
    );
    expectFatal
    (
        "type logNormal; mean 1.5e-3; standardDeviation -1e-4;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "standardDeviation"
    );
    expectFatal
    (
        "type logNormal; muLn -6.5; sigmaLn 0;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "sigmaLn"
    );
}


TEST(psdModelBadInput, meanOutsideBounds)
{
    expectFatal
    (
        "type normal; mean 3e-3; standardDeviation 1e-4;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "mean"
    );
    expectFatal
    (
        "type logNormal; mean 0.5e-3; standardDeviation 1e-4;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "mean"
    );
    expectFatal
    (
        "type logNormal; muLn -3; sigmaLn 0.2;"
        "minDiameter 1e-3; maxDiameter 2e-3;",
        "muLn"
    );
}


TEST(psdModelBadInput, logNormalParameters)
{
    expectFatal
    (
        "type logNormal; mean 1.5e-3; standardDeviation 1e-4; muLn -6.5;"
        "sigmaLn 0.1; minDiameter 1e-3; maxDiameter 2e-3;",
        "both"
    );
    expectFatal
    (
        "type logNormal; minDiameter 1e-3; maxDiameter 2e-3;",
        "neither"
    );
}


TEST(psdModelBadInput, tables)
{
    const auto tab = [](const fileName& f, const std::string& kind)
    {
        return "type tabulated; tableType " + kind + "; file \"" + f + "\";";
    };

    expectFatal
    (
        tab(testDir().write("nonAscending.dat", "1e-3 0\n3e-3 0.5\n2e-3 1\n"), "cdf"),
        "ascending"
    );
    expectFatal
    (
        tab(testDir().write("decreasing.dat", "1e-3 0\n2e-3 0.6\n3e-3 0.5\n"), "cdf"),
        "nondecreasing"
    );
    expectFatal
    (
        tab(testDir().write("firstNonZero.dat", "1e-3 0.1\n2e-3 1\n"), "cdf"),
        "must be 0"
    );
    expectFatal
    (
        tab(testDir().write("flat.dat", "1e-3 0\n2e-3 0\n"), "cdf"),
        "normalised"
    );
    expectFatal
    (
        tab(testDir().write("negative.dat", "1e-3 1\n2e-3 -1\n3e-3 1\n"), "pdf"),
        "non-negative"
    );
    expectFatal
    (
        tab(testDir().write("zero.dat", "1e-3 0\n2e-3 0\n3e-3 0\n"), "pdf"),
        "normalised"
    );
    expectFatal
    (
        tab(testDir().write("text.dat", "1e-3 0\n2e-3 abc\n"), "cdf"),
        "line 2"
    );
    expectFatal
    (
        tab(testDir().write("oneRow.dat", "1e-3 0\n"), "cdf"),
        "at least 2"
    );
    expectFatal(tab(testDir().write("ok.dat", "1e-3 0\n2e-3 1\n"), "cmf"), "cmf");
    expectFatal(tab("/nonexistent/psd.dat", "cdf"), "file");
}


TEST(psdModelBadInput, fromFile)
{
    const fileName f = testDir().write("list.csv", "d,v\n1e-3,1\n-2e-3,1\n");
    expectFatal("type fromFile; file \"/nonexistent/p.csv\"; column 0;", "file");
    expectFatal("type fromFile; file \"particles.h5\"; column 0;", "HDF5");
    expectFatal("type fromFile; file \"" + f + "\"; column dp;", "column");
    expectFatal
    (
        "type fromFile; file \"" + f + "\"; column d; header false;",
        "header"
    );
    expectFatal("type fromFile; file \"" + f + "\"; column d;", "line 3");
    expectFatal("type fromFile; file \"" + f + "\"; column 5; header true;", "column");
}


TEST(psdModelBadInput, nonFiniteNumbersNameFileAndLine)
{
    // Read as text and range checked: nan, inf, an overflowing 1e400 and
    // a denormal-free but huge 1e300 are errors naming the file and line
    for (const char* bad : {"nan", "inf", "1e400", "-1e400", "1e300", "2e-3x"})
    {
        const std::string b(bad);
        const fileName t = testDir().write
        (
            "tab_" + b + ".dat", "1e-3 0\n" + b + " 0.5\n3e-3 1\n"
        );
        expectFatal
        (
            "type tabulated; tableType cdf; file \"" + t + "\";", "line 2"
        );
        const fileName v = testDir().write
        (
            "val_" + b + ".dat", "1e-3 0\n2e-3 " + b + "\n3e-3 1\n"
        );
        expectFatal
        (
            "type tabulated; tableType cdf; file \"" + v + "\";", "line 2"
        );
        const fileName c = testDir().write
        (
            "csv_" + b + ".csv", "d\n1e-3\n" + b + "\n"
        );
        expectFatal("type fromFile; file \"" + c + "\"; column d;", "line 3");
        expectFatal("type fromFile; file \"" + c + "\"; column d;", c);
    }
}


TEST(psdModelBadInput, hdf5DatasetIsAQuotedPath)
{
    // dataset is a path: not a word; a relative one is refused by name
    expectFatal
    (
        "type fromFile; file \"/nonexistent/c.h5\"; dataset \"particles/d\";",
        "dataset"
    );
}


TEST(psdModelBadInput, unknownKeywordsNameTheNearest)
{
    // Every model's entries are checked: a typo names itself and the
    // nearest keyword of that model (the model's own default is not used)
    const fileName csv = testDir().write("typo.csv", "d\n1e-3\n2e-3\n");
    const fileName tab = testDir().write("typo.dat", "1e-3 0\n2e-3 1\n");
    const struct { std::string text, typo, nearest; } cases[] =
    {
        {"type fixed; diamter 1e-3;", "diamter", "diameter"},
        {"type fixed; diameter 1e-3; bsis mass;", "bsis", "basis"},
        {
            "type uniform; minDiameter 1e-3; maxDiameter 2e-3; maxDiamter 3e-3;",
            "maxDiamter", "maxDiameter"
        },
        {
            "type normal; mean 1.5e-3; standardDeviaton 1e-4;"
            " minDiameter 1e-3; maxDiameter 2e-3;",
            "standardDeviaton", "standardDeviation"
        },
        {
            "type logNormal; muLn -6.5; sigmaln 0.1;"
            " minDiameter 1e-3; maxDiameter 2e-3;",
            "sigmaln", "sigmaLn"
        },
        {
            "type tabulated; tabletype cdf; file \"" + tab + "\";",
            "tabletype", "tableType"
        },
        {
            "type fromFile; file \"" + csv + "\"; column d; seperator \",\";",
            "seperator", "separator"
        }
    };
    for (const auto& c : cases)
    {
        expectFatal(c.text, "Unknown entry '" + c.typo + "'");
        expectFatal(c.text, "did you mean '" + c.nearest + "'");
    }
    // The entries of the other file format would be ignored: errors
    expectFatal
    (
        "type fromFile; file \"" + csv + "\"; column d; dataset \"/particles/d\";",
        "'dataset' in dictionary"
    );
    expectFatal
    (
        "type fromFile; file \"/nonexistent/c.h5\"; header true;",
        "'header' in dictionary"
    );
}


TEST(psdModelBadInput, selection)
{
    expectFatal("type gaussian; diameter 1e-3;", "gaussian");
    expectFatal("type fixed; diameter 1e-3; basis volume;", "volume");
}


TEST(psdModel, report)
{
    const auto model = makeModel
    (
        "type uniform; minDiameter 1e-3; maxDiameter 3e-3; basis mass;"
    );
    OStringStream os;
    model->report(os);
    const std::string s(os.str());
    EXPECT_NE(s.find("uniform"), std::string::npos);
    EXPECT_NE(s.find("mass"), std::string::npos);
}


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);

    FatalError.throwExceptions();
    FatalIOError.throwExceptions();

    return RUN_ALL_TESTS();
}


// ************************************************************************* //
