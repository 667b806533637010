// Segregation curve of a synthetic discharge record, discharge monitor
// output, and bad input
#include "insertionTestTools.H"
#include "insertionManager.H"
#include "dischargeMonitor.H"
#include "IFstream.H"

using namespace Foam;
using namespace insTest;
typedef dem::dischargeMonitor::samplePoint samplePoint;

namespace
{

dem::massLedger::event ev(label phase, scalar m)
{
    return {0, 0, phase, 1e-3, m};
}

} // End anonymous namespace


TEST(segregation, syntheticRecordExact)
{
    // 100 particles of 1 kg: 25 fines first, then 75 coarse. Initial
    // packing 200 kg with 50 kg fines (fraction 1/4); 4 samples of 25 kg.
    std::vector<dem::massLedger::event> events;
    events.push_back(ev(1, 7));          // before the start: ignored
    for (label k = 0; k < 100; ++k) events.push_back(ev(k < 25 ? 0 : 1, 1));
    const std::vector<samplePoint> c =
        dem::dischargeMonitor::segregationCurve(events, 1, 0, 200, 50, 4);
    ASSERT_EQ(c.size(), 4u);
    const scalar gammaF[4] = {4, 0, 0, 0};
    for (label j = 0; j < 4; ++j)
    {
        EXPECT_DOUBLE_EQ(c[j].gammaBar, 25.0*(j + 1)/200);
        EXPECT_DOUBLE_EQ(c[j].gammaF, gammaF[j]);
        EXPECT_DOUBLE_EQ(c[j].mass, 25);
    }
}


TEST(segregation, unequalMassesMidpointRule)
{
    // Masses 1, 3 (fines), 2, 2 (coarse): total 8, K = 2, Ms = 4.
    // Midpoints 0.5, 2.5, 5, 7: samples {1, 3} and {2, 2}.
    // Initial 16 kg with 4 kg fines (fraction 1/4).
    std::vector<dem::massLedger::event> events
    {
        ev(0, 1), ev(0, 3), ev(1, 2), ev(1, 2)
    };
    const std::vector<samplePoint> c =
        dem::dischargeMonitor::segregationCurve(events, 0, 0, 16, 4, 2);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_DOUBLE_EQ(c[0].gammaF, 4);
    EXPECT_DOUBLE_EQ(c[0].gammaBar, 0.25);
    EXPECT_DOUBLE_EQ(c[1].gammaF, 0);
    EXPECT_DOUBLE_EQ(c[1].gammaBar, 0.5);

    // Mixed: 1 fine per 3 kg sample in 2 samples of equal composition
    std::vector<dem::massLedger::event> mixed
    {
        ev(0, 1), ev(1, 2), ev(0, 1), ev(1, 2)
    };
    const std::vector<samplePoint> m =
        dem::dischargeMonitor::segregationCurve(mixed, 0, 0, 12, 4, 2);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_DOUBLE_EQ(m[0].gammaF, 1);
    EXPECT_DOUBLE_EQ(m[1].gammaF, 1);
    EXPECT_DOUBLE_EQ(m[1].gammaBar, 0.5);
}


TEST(dischargeMonitor, writesFilesFromManager)
{
    const std::string c =
        "injection { bed { type fillRegion; seed 1;"
        "  region { type box; min (0 0 0); max (0.02 0.02 0.02); }"
        "  phases { fines { number 200; } coarse { number 30; } }"
        "  U (0 0 -1); } }"
        "outlets { bottom { type plane; point (0 0 0.01); normal (0 0 -1);"
        "  openTime 0.001; } }"
        "monitors { discharge { type discharge; fines fines; nSamples 5;"
        "  startTime 0.001; writeInterval 0.002; } }";
    const dictionary dict(demTest::dictFrom(materials(c)));
    dem::demCloud cloud(dict, Zero);
    const fileName root = tempDir();
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, root
    );
    ASSERT_EQ(cloud.functions().size(), 3);
    while (cloud.time() < 0.03) cloud.step();
    const auto& mon =
        dynamic_cast<const dem::dischargeMonitor&>(cloud.functions()[2]);
    EXPECT_TRUE(mon.started());
    // All particles were in the domain when the outlet opened
    EXPECT_NEAR
    (
        mon.initialMass(),
        ledger->massInserted(0) + ledger->massInserted(1),
        1e-12
    );
    EXPECT_TRUE(ledger->balanced(cloud.particles()));
    EXPECT_GT(ledger->nRemoved(0), 0);
    const fileName dir = root/"discharge"/"0";
    EXPECT_TRUE(isFile(dir/"discharge.dat"));
    EXPECT_TRUE(isFile(dir/"segregation.dat"));
    const std::vector<samplePoint> s = mon.segregation();
    ASSERT_FALSE(s.empty());
    EXPECT_LE(s.back().gammaBar, 1 + 1e-12);
}


TEST(badInput, unpackableVolumeFraction)
{
    const std::string c =
        "injection { bed { type fillRegion; maxFailures 100;"
        "  region { type box; min (0 0 0); max (0.01 0.01 0.01); }"
        "  phases { coarse { volumeFraction 0.6; } } } }";
    const dictionary dict(demTest::dictFrom(materials(c)));
    dem::demCloud cloud(dict, Zero);
    dem::insertionManager::addFunctions(cloud, dict, fileName::null, tempDir());
    try
    {
        cloud.step();
        FAIL() << "no error for an unpackable volume fraction";
    }
    catch (const Foam::error& e)
    {
        EXPECT_NE(std::string(e.message()).find("cannot be packed"),
            std::string::npos) << e.message();
    }
}


TEST(badInput, unknownPhaseMissingStlUnknownType)
{
    const auto run = [](const std::string& c)
    {
        const dictionary dict(demTest::dictFrom(materials(c)));
        dem::demCloud cloud(dict, Zero);
        dem::insertionManager::addFunctions
        (
            cloud, dict, tempDir(), tempDir()
        );
    };
    EXPECT_THROW
    (
        run
        (
            "injection { bed { type fillRegion;"
            " region { type box; min (0 0 0); max (1 1 1); }"
            " phases { sand { number 3; } } } }"
        ),
        Foam::error
    );
    EXPECT_THROW
    (
        run
        (
            "injection { bed { type fillRegion;"
            " region { type triSurface; file \"missing.stl\"; }"
            " phases { fines { number 3; } } } }"
        ),
        Foam::error
    );
    EXPECT_THROW
    (
        run("outlets { o { type sieve; } }"),
        Foam::error
    );
    EXPECT_THROW
    (
        run("monitors { m { type discharge; fines sand; } }"),
        Foam::error
    );
    EXPECT_THROW
    (
        run
        (
            "injection { bed { type fillRegion;"
            " region { type box; min (0 0 0); max (1 1 1); }"
            " phases { fines { volumeFraction 1.5; } } } }"
        ),
        Foam::error
    );
}


TEST(badInput, misspeltModelKeywordsNameNearest)
{
    const auto msgOf = [](const std::string& c)
    {
        try
        {
            const dictionary dict(demTest::dictFrom(materials(c)));
            dem::demCloud cloud(dict, Zero);
            dem::insertionManager::addFunctions(cloud, dict, tempDir(), tempDir());
        }
        catch (const Foam::error& e)
        {
            return std::string(e.message());
        }
        return std::string();
    };
    const struct { const char* text; const char* nearest; } cases[] =
    {
        {
            "outlets { o { type plane; point (0 0 0); normal (0 0 -1);"
            " checkIntreval 5; } }", "checkInterval"
        },
        {
            "monitors { m { type discharge; fines fines; nSample 4; } }",
            "nSamples"
        },
        {
            "injection { f { type massInflow;"
            " patch { type disc; centre (0 0 0.1); normal (0 0 -1); radius 0.01; }"
            " phases { fines { U (0 0 -1); alpha 0.1; totalmass 1; } } } }",
            "totalMass"
        },
        {
            "injection { b { type fillRegion; maxFailure 10;"
            " region { type box; min (0 0 0); max (1 1 1); }"
            " phases { fines { number 3; } } } }", "maxFailures"
        },
        {
            "walls { w { type plane; point (0 0 0); normal (0 0 1);"
            " material steel; activeUnitl 1; } }", "activeUntil"
        },
        // Region, inflow patch, stage and size distribution dictionaries
        {
            "injection { b { type fillRegion;"
            " region { type box; min (0 0 0); maks (1 1 1); }"
            " phases { fines { number 3; } } } }", "max"
        },
        {
            "injection { b { type fillRegion;"
            " region { type cylinder; point1 (0 0 0); point2 (0 0 1);"
            " raduis 0.1; } phases { fines { number 3; } } } }", "radius"
        },
        {
            "outlets { o { type outsideRegion;"
            " region { type box; minn (0 0 0); max (1 1 1); } } }", "min"
        },
        {
            "injection { f { type massInflow;"
            " patch { type disc; centre (0 0 0.1); normal (0 0 -1); radus 0.01; }"
            " phases { fines { U (0 0 -1); alpha 0.1; totalMass 1; } } } }",
            "radius"
        },
        {
            "injection { f { type massInflow;"
            " patch { type polygon; point ((0 0 0) (1 0 0) (0 1 0)); }"
            " phases { fines { U (0 0 1); alpha 0.1; totalMass 1; } } } }",
            "points"
        },
        {
            "injection { b { type fillRegion; stages ("
            " { region { type box; min (0 0 0); max (1 1 1); }"
            "   phases { fines { number 3; } } Uo (0 0 -1); } ); } }", "U"
        },
        {
            "injection { b { type fillRegion; stages ("
            " { region { type box; min (0 0 0); max (1 1 1); }"
            "   phases { fines { nubmer 3; } } } ); } }", "number"
        },
        {
            "injection { b { type fillRegion;"
            " region { type box; min (0 0 0); max (1 1 1); }"
            " phases { fines { number 3;"
            "  sizeDistribution { type fixed; diamter 1e-3; } } } } }",
            "diameter"
        }
    };
    for (const auto& c : cases)
    {
        const std::string msg = msgOf(c.text);
        EXPECT_NE
        (
            msg.find("did you mean '" + std::string(c.nearest) + "'"),
            std::string::npos
        ) << c.text << ": " << msg;
    }
}


TEST(badInput, stagesWithRegionOrPhases)
{
    // Stages replace the single stage: a region or phases beside them
    // would be ignored, so it is an error
    const dictionary dict
    (
        demTest::dictFrom
        (
            materials
            (
                "injection { b { type fillRegion;"
                " region { type box; min (0 0 0); max (1 1 1); }"
                " stages ( { region { type box; min (0 0 0); max (1 1 1); }"
                "  phases { fines { number 3; } } } ); } }"
            )
        )
    );
    dem::demCloud cloud(dict, Zero);
    try
    {
        dem::insertionManager::addFunctions(cloud, dict, tempDir(), tempDir());
        FAIL() << "no error for stages beside a region";
    }
    catch (const Foam::error& e)
    {
        const std::string msg(e.message());
        EXPECT_NE(msg.find("not both"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'region'"), std::string::npos) << msg;
    }
}
