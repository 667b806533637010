// fillRegion: target masses, no overlap, containment in box, cylinder and
// STL regions, layered stages, reproducibility
#include "insertionTestTools.H"
#include "fillRegion.H"
#include "region.H"

using namespace Foam;
using namespace insTest;

namespace
{

//- Fill the cloud with one fillRegion built from the entry text
std::shared_ptr<dem::massLedger> fill
(
    dem::demCloud& cloud,
    const std::string& entry,
    const fileName& surfaceDir = fileName::null
)
{
    auto ledger = std::make_shared<dem::massLedger>(cloud.materials().nPhases());
    autoPtr<dem::injectionModel> inj = dem::injectionModel::New
    (
        "fill", demTest::dictFrom(entry), cloud, surfaceDir, ledger
    );
    dynamic_cast<dem::fillRegion&>(inj()).execute(cloud);
    return ledger;
}

//- Check targets: fines 0.01 kg, coarse volume fraction 0.1 of V
void checkTargets(const dem::demCloud& cloud, scalar V)
{
    const dem::particleStore& p = cloud.particles();
    const scalar mFineMax = sphereMass(2500, 1.5e-3);
    const scalar mCoarse = sphereMass(2500, 3e-3);
    EXPECT_NEAR(phaseMass(p, 0), 0.01, mFineMax);
    EXPECT_NEAR(phaseMass(p, 1), 0.1*2500*V, mCoarse);
    EXPECT_GT(phaseMass(p, 0), 0.01 - mFineMax);
    EXPECT_LT(maxOverlapRatio(p), 1e-6);
}

const std::string phases =
    " phases { fines { mass 0.01; } coarse { volumeFraction 0.1; } } ";

} // End anonymous namespace


TEST(fillRegion, boxTargetsNoOverlapInside)
{
    auto cloud = demTest::makeCloud(materials());
    fill
    (
        *cloud,
        "type fillRegion; seed 3;"
        " region { type box; min (0 0 0); max (0.04 0.03 0.05); }" + phases
    );
    const scalar V = 0.04*0.03*0.05;
    checkTargets(*cloud, V);
    const dem::particleStore& p = cloud->particles();
    ASSERT_GT(p.size(), 1000);
    const vector hi(0.04, 0.03, 0.05);
    for (label i = 0; i < p.size(); ++i)
    {
        const scalar r = 0.5*p.d()[i];
        for (direction d = 0; d < 3; ++d)
        {
            EXPECT_GE(p.x()[i][d] - r, 0);
            EXPECT_LE(p.x()[i][d] + r, hi[d]);
        }
    }
}


TEST(fillRegion, cylinderTargetsNoOverlapInside)
{
    auto cloud = demTest::makeCloud(materials());
    // Tilted axis: checks the general geometry
    const point p1(0.01, 0, 0), p2(0.01, 0.03, 0.04);
    const scalar R = 0.02;
    fill
    (
        *cloud,
        "type fillRegion; seed 5; region { type cylinder;"
        " point1 (0.01 0 0); point2 (0.01 0.03 0.04); radius 0.02; }" + phases
    );
    const scalar L = mag(p2 - p1);
    checkTargets(*cloud, constant::mathematical::pi*R*R*L);
    const dem::particleStore& p = cloud->particles();
    const vector a((p2 - p1)/L);
    for (label i = 0; i < p.size(); ++i)
    {
        const scalar r = 0.5*p.d()[i];
        const vector dx(p.x()[i] - p1);
        const scalar s = dx & a;
        EXPECT_GE(s, r);
        EXPECT_LE(s, L - r);
        EXPECT_LE(mag(dx - s*a), R - r + 1e-12);
    }
}


TEST(fillRegion, stlCubeTargetsNoOverlapInside)
{
    const fileName dir = tempDir();
    mkDir(dir);
    writeCubeStl(dir/"cube.stl", 0.01, 0.05);
    autoPtr<dem::region> reg = dem::region::New
    (
        demTest::dictFrom("type triSurface; file \"cube.stl\";"), dir
    );
    // STL stores single precision: relative tolerance 1e-6
    EXPECT_NEAR(reg->volume(), 0.04*0.04*0.04, 1e-6*0.04*0.04*0.04);
    EXPECT_TRUE(reg->inside(point(0.03, 0.03, 0.03)));
    EXPECT_FALSE(reg->inside(point(0.03, 0.03, 0.051)));
    EXPECT_FALSE(reg->contains(point(0.03, 0.03, 0.0495), 1e-3));

    auto cloud = demTest::makeCloud(materials());
    fill
    (
        *cloud,
        "type fillRegion; seed 7;"
        " region { type triSurface; file \"cube.stl\"; }" + phases,
        dir
    );
    checkTargets(*cloud, 0.04*0.04*0.04);
    const dem::particleStore& p = cloud->particles();
    for (label i = 0; i < p.size(); ++i)
    {
        const scalar r = 0.5*p.d()[i];
        for (direction d = 0; d < 3; ++d)
        {
            EXPECT_GE(p.x()[i][d] - r, 0.01 - 1e-8);
            EXPECT_LE(p.x()[i][d] + r, 0.05 + 1e-8);
        }
    }
}


TEST(fillRegion, stagesLayeredAndReproducible)
{
    const std::string entry =
        "type fillRegion; seed 11; stages ("
        " { region { type box; min (0 0 0); max (0.02 0.02 0.02); }"
        "   phases { coarse { number 60; } } }"
        " { region { type box; min (0 0 0.02); max (0.02 0.02 0.04); }"
        "   phases { fines { number 300; } } U (0 0 -0.5); } );";
    auto c1 = demTest::makeCloud(materials());
    auto c2 = demTest::makeCloud(materials());
    auto ledger = fill(*c1, entry);
    fill(*c2, entry);
    const dem::particleStore& p = c1->particles();
    ASSERT_EQ(p.size(), 360);
    EXPECT_EQ(ledger->nInserted(1), 60);
    EXPECT_EQ(ledger->nInserted(0), 300);
    for (label i = 0; i < p.size(); ++i)
    {
        const bool lower = p.phase()[i] == 1;
        EXPECT_EQ(lower, p.x()[i].z() < 0.02);
        EXPECT_EQ(p.U()[i], lower ? vector::zero : vector(0, 0, -0.5));
        EXPECT_EQ(p.x()[i], c2->particles().x()[i]);
        EXPECT_EQ(p.d()[i], c2->particles().d()[i]);
    }
    EXPECT_LT(maxOverlapRatio(p), 1e-6);
    EXPECT_TRUE(ledger->balanced(p));
}
