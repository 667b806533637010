// Wall contacts: oblique impact (Walton's sliding solution), the static
// overlap m g/kn, and one contact where triangles share an edge or vertex.
#include "demTestTools.H"
#include "mathematicalConstants.H"
#include "OFstream.H"
#include "OSspecific.H"

using namespace demTest;

namespace
{
const std::string floorWall =
    " walls { floor { type plane; point (0 0 0); normal (0 0 1);"
    " material steel; } }";

// A flat square [-L, L]^2 at z = 0: four triangles around the centre
// vertex, each sharing edges with two others (ASCII STL)
fileName writeSquareStl(const double L)
{
    const fileName dir = "demTest_triSurface";
    mkDir(dir);
    OFstream os(dir/"square.stl");
    const point c(0, 0, 0);
    const point q[4] = {{-L, -L, 0}, {L, -L, 0}, {L, L, 0}, {-L, L, 0}};
    os  << "solid square\n";
    for (int k = 0; k < 4; ++k)
    {
        const point& a = q[k];
        const point& b = q[(k + 1) % 4];
        os  << "facet normal 0 0 1\n outer loop\n"
            << "  vertex " << c.x() << ' ' << c.y() << ' ' << c.z() << '\n'
            << "  vertex " << a.x() << ' ' << a.y() << ' ' << a.z() << '\n'
            << "  vertex " << b.x() << ' ' << b.y() << ' ' << b.z() << '\n'
            << " endloop\nendfacet\n";
    }
    os  << "endsolid square\n";
    return dir;
}
}


TEST(obliqueImpact, waltonSliding)
{
    const double mu = 0.1, e = 0.9, vn = 1.0, vt = 2.0, d = 2e-3;
    ASSERT_GT(vt, 3.5*mu*(1 + e)*vn);
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", e, mu) + " collisionTimeRatio 200;"
        // Stiff (overlap 1 % of r): Walton's theory is for rigid spheres
        " interactions { a-steel { kn 1e5; } }"
      + floorWall
    );
    cloud->addParticle(vector(0, 0, 0.5*d + 1e-6), vector(vt, 0, -vn), d, 0);
    const dem::particleStore& p = cloud->particles();
    bool touched = false;
    while (cloud->time() < 0.1)
    {
        cloud->step();
        if (p.x()[0].z() < 0.5*d) touched = true;
        else if (touched) break;
    }
    ASSERT_TRUE(touched);
    // Impulse J_t = mu (1 + e) m vn: dv_t = -J_t/m, d omega = 5 J_t/(2 m r)
    EXPECT_NEAR(p.U()[0].x(), vt - mu*(1 + e)*vn, 0.01*mu*(1 + e)*vn);
    EXPECT_NEAR(p.U()[0].z(), e*vn, 0.01*e*vn);
    const double omegaRef = 5*mu*(1 + e)*vn/d;
    EXPECT_NEAR(p.omega()[0].y(), omegaRef, 0.01*omegaRef);
}


TEST(staticOverlap, sphereOnPlane)
{
    // At rest the dashpot's speeds (predicted and the last step's) vanish:
    // the overlap is m g/kn to 0.01 %, also at e = 0.1 (zeta > 1)
    const double d = 2e-3;
    for (const double e : {0.1, 0.3})
    {
        auto cloud = makeCloud
        (
            materials("linearSpringDashpot", e, 0.3) + floorWall,
            vector(0, 0, -9.81)
        );
        cloud->addParticle(vector(0, 0, 0.5*d), Zero, d, 0);
        while (cloud->time() < 0.2) cloud->step();
        const dem::particleStore& p = cloud->particles();
        const double ref = p.m()[0]*9.81/1000;
        EXPECT_NEAR(0.5*d - p.x()[0].z(), ref, 1e-4*ref) << "e " << e;
    }
}


// Vertical force on a sphere resting with a given overlap at (x, y)
namespace
{
double restingForce(const std::string& wallDict, const fileName& dir, double x, double y)
{
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.3) + wallDict,
        Zero,
        dir
    );
    const double d = 2e-3, delta = 1e-5;
    cloud->addParticle(vector(x, y, 0.5*d - delta), Zero, d, 0);
    cloud->setTimeStep();
    cloud->step();
    return cloud->particles().f()[0].z();
}
}

TEST(triangulatedWall, sharedEdgeAndVertexGiveOneContact)
{
    const fileName dir = writeSquareStl(0.01);
    const std::string stlWall =
        " walls { square { type triSurface; file \"square.stl\";"
        " material steel; } }";
    const double ref = restingForce(floorWall, dir, 0.003, 0.001);
    ASSERT_GT(ref, 0);
    // Face interior, a shared edge (the diagonal x = y), the shared centre
    // vertex, and the first contact of a sphere rolling across an edge
    EXPECT_NEAR(restingForce(stlWall, dir, 0.003, 0.001), ref, 1e-9*ref);
    EXPECT_NEAR(restingForce(stlWall, dir, 0.002, 0.002), ref, 1e-9*ref);
    EXPECT_NEAR(restingForce(stlWall, dir, 0, 0), ref, 1e-9*ref);
    EXPECT_NEAR(restingForce(stlWall, dir, 0.004, -0.004), ref, 1e-9*ref);
    rmDir(dir);
}


// A sphere rolling without slip down an incline holds its friction force
// in the tangential spring; rolling across the shared edges of the STL
// square it must keep that history, so its path equals the plane's
TEST(triangulatedWall, rollingAcrossSharedEdgesKeepsHistory)
{
    const fileName dir = writeSquareStl(0.01);
    const double th = 20*constant::mathematical::pi/180;
    const vector g(9.81*std::sin(th), 0, -9.81*std::cos(th));
    auto path = [&](const std::string& walls)
    {
        auto cloud = makeCloud
        (
            materials("linearSpringDashpot", 0.5, 0.5) + walls, g, dir
        );
        const double d = 1e-3;
        const double m = 2500*constant::mathematical::pi*d*d*d/6;
        cloud->addParticle
        (
            vector(-0.004, 0.0015, 0.5*d - m*9.81*std::cos(th)/1000), Zero, d, 0
        );
        std::vector<vector> xs;
        while (cloud->particles().x()[0].x() < 0.004 && cloud->time() < 0.2)
        {
            cloud->step();
            xs.push_back(cloud->particles().x()[0]);
        }
        return xs;
    };
    const std::vector<vector> plane = path(floorWall);
    const std::vector<vector> stl = path
    (
        " walls { square { type triSurface; file \"square.stl\";"
        " material steel; } }"
    );
    ASSERT_GT(plane.back().x(), 0.003);
    ASSERT_EQ(plane.size(), stl.size());
    double err = 0;
    for (size_t k = 0; k < plane.size(); ++k)
    {
        err = max(err, mag(plane[k] - stl[k]));
    }
    EXPECT_LT(err, 1e-12);
    rmDir(dir);
}


// The search grid of a triangulated wall stays within maxBins: a binSize
// needing more stops naming both; the automatic size grows to fit, and a
// coarse grid finds the same contact
TEST(triangulatedWall, searchGridWithinMaxBins)
{
    const fileName dir = writeSquareStl(0.01);
    const std::string square =
        " walls { square { type triSurface; file \"square.stl\";"
        " material steel; ";
    std::string msg;
    try
    {
        // 2 cm / 1e-5 m: 2000 x 2000 cells
        makeCloud
        (
            materials("linearSpringDashpot", 0.5, 0.3)
          + square + "binSize 1e-5; } }",
            Zero, dir
        );
    }
    catch (const Foam::error& err)
    {
        msg = err.message();
    }
    EXPECT_NE(msg.find("maxBins"), std::string::npos) << msg;
    EXPECT_NE(msg.find("binSize"), std::string::npos) << msg;

    const double ref = restingForce(floorWall, dir, 0.003, 0.001);
    EXPECT_NEAR
    (
        restingForce(square + "maxBins 4; } }", dir, 0.003, 0.001),
        ref, 1e-9*ref
    );
    rmDir(dir);
}
