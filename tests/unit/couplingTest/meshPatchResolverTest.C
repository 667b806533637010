// Mesh patches in demProperties: a massInflow patch becomes the convex
// polygon of the mesh patch oriented into the domain, an outlet patch a
// plane with the outward normal; unknown, non-planar and unreachable
// entries stop with an error before any DEM step.
#include "meshPatchResolver.H"
#include "Time.H"
#include "polyMesh.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include <gtest/gtest.h>
#include <fstream>
#include <memory>

using namespace Foam;

namespace
{
// Box [0 1]x[0 0.5]x[0 0.25] with patches top, bottom and sides
struct boxCase
{
    fileName dir;
    std::unique_ptr<Time> runTime;
    std::unique_ptr<polyMesh> mesh;

    boxCase()
    {
        char tmpl[] = "/tmp/patchResolverXXXXXX";
        dir = mkdtemp(tmpl);
        mkDir(dir/"system");
        std::ofstream(dir/"system/controlDict")
            << "FoamFile { version 2.0; format ascii; class dictionary;"
               " object controlDict; }\n"
               "application none; startFrom startTime; startTime 0;"
               " stopAt endTime; endTime 1; deltaT 1; writeControl timeStep;"
               " writeInterval 1;\n";
        std::ofstream(dir/"system/blockMeshDict")
            << "FoamFile { version 2.0; format ascii; class dictionary;"
               " object blockMeshDict; }\n"
               "vertices ((0 0 0) (1 0 0) (1 0.5 0) (0 0.5 0)"
               " (0 0 0.25) (1 0 0.25) (1 0.5 0.25) (0 0.5 0.25));\n"
               "blocks (hex (0 1 2 3 4 5 6 7) (4 2 2) simpleGrading (1 1 1));\n"
               "boundary ( top { type patch; faces ((4 5 6 7)); }"
               " bottom { type patch; faces ((0 3 2 1)); }"
               " sides { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)"
               " (3 7 6 2)); } );\n";
        const std::string cmd("cd " + dir + " && blockMesh > log 2>&1");
        if (std::system(cmd.c_str()) != 0) throw std::runtime_error("blockMesh");
        runTime.reset
        (
            new Time(Time::controlDictName, fileName(dir.path()), fileName(dir.name()))
        );
        mesh.reset
        (
            new polyMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion, runTime->timeName(), *runTime,
                    IOobject::MUST_READ
                )
            )
        );
    }

    ~boxCase() { mesh.reset(); runTime.reset(); rmDir(dir); }

    dictionary resolve(const std::string& s) const
    {
        IStringStream is(s);
        return meshPatchResolver(*mesh).resolve(dictionary(is));
    }

    std::string errorOf(const std::string& s) const
    {
        try { resolve(s); }
        catch (const error& e) { return e.message(); }
        return "";
    }
};
}


TEST(meshPatchResolver, inflowPolygonAndOutletPlane)
{
    boxCase c;
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    ASSERT_EQ
    (
        c.errorOf
        (
            "injection { feed { type massInflow; patch { type meshPatch;"
            " patch top; } } } outlets { out { type meshPatch; patch bottom; } }"
        ),
        ""
    );
    const dictionary d = c.resolve
    (
        "injection { feed { type massInflow; patch { type meshPatch;"
        " patch top; } } }"
        " outlets { out { type meshPatch; patch bottom; } }"
    );
    const dictionary& pd = d.subDict("injection").subDict("feed").subDict("patch");
    EXPECT_EQ(pd.get<word>("type"), "polygon");
    const List<point> pts(pd.get<List<point>>("points"));
    ASSERT_EQ(pts.size(), 4);
    vector area(Zero);
    forAll(pts, i)
    {
        EXPECT_NEAR(pts[i].z(), 0.25, 1e-12);
        area += 0.5*(pts[i] ^ pts[(i + 1) % pts.size()]);
    }
    // The whole top face, oriented into the domain (-z)
    EXPECT_NEAR(area.z(), -0.5, 1e-12);

    const dictionary& od = d.subDict("outlets").subDict("out");
    EXPECT_EQ(od.get<word>("type"), "plane");
    EXPECT_LT(mag(od.get<point>("point") - point(0.5, 0.25, 0)), 1e-12);
    EXPECT_LT(mag(od.get<vector>("normal") - vector(0, 0, -1)), 1e-12);
}


TEST(meshPatchResolver, badInputBeforeAnyStep)
{
    boxCase c;
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    std::string msg = c.errorOf("outlets { out { type meshPatch; patch outlet; } }");
    EXPECT_NE(msg.find("outlet"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bottom"), std::string::npos) << msg;

    msg = c.errorOf("outlets { out { type meshPatch; patch sides; } }");
    EXPECT_NE(msg.find("not planar"), std::string::npos) << msg;

    msg = c.errorOf
    (
        "outlets { out { type plane; point (0 0 -1); normal (0 0 -1); } }"
    );
    EXPECT_NE(msg.find("cannot be reached"), std::string::npos) << msg;

    // A reachable plane passes
    EXPECT_EQ
    (
        c.errorOf("outlets { out { type plane; point (0 0 0.1); normal (0 0 -1); } }"),
        ""
    );
}
