// Wall contacts: oblique impact (Walton's sliding solution), the static
// overlap m g/kn, one contact where triangles share an edge or vertex, and
// the triangles' plane test at the contact's boundary.
#include "demTestTools.H"
#include "mathematicalConstants.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "triangleClosestPoint.H"
#include "Random.H"
#include <set>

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


namespace
{

//- An ASCII STL of n triangles, vertices to 17 digits
void writeStl
(
    const fileName& file,
    const std::string& name,
    const FixedList<point, 3>* tri,
    const size_t n
)
{
    OFstream os(file);
    os.precision(17);
    os  << "solid " << name.c_str() << '\n';
    for (size_t k = 0; k < n; ++k)
    {
        os  << "facet normal 0 0 1\n outer loop\n";
        for (const point& v : tri[k])
        {
            os  << "  vertex " << v.x() << ' ' << v.y() << ' ' << v.z()
                << '\n';
        }
        os  << " endloop\nendfacet\n";
    }
    os  << "endsolid " << name.c_str() << '\n';
}

} // End anonymous namespace


// The search grid bins a triangle in the cells of its box that its plane
// cuts: a slanted cone's facets (whose boxes hold the cone's interior) are
// found exactly where a brute-force search over every triangle finds
// them within range, at points near and far from the surface, on grids of
// twice the range (the cloud's) and of the triangles' size
TEST(triangulatedWall, searchGridFindsEveryTriangleInRange)
{
    const fileName dir = "demTest_cone";
    mkDir(dir);
    // A cone from r 1 cm at z = 0 to 5 cm at z = 4 cm, 24 sectors
    std::vector<FixedList<point, 3>> tri;
    const label nSec = 24;
    for (label s = 0; s < nSec; ++s)
    {
        const scalar pi = constant::mathematical::pi;
        const scalar a0 = 2*pi*s/nSec, a1 = 2*pi*(s + 1)/nSec;
        const point p0(0.01*std::cos(a0), 0.01*std::sin(a0), 0);
        const point p1(0.01*std::cos(a1), 0.01*std::sin(a1), 0);
        const point q0(0.05*std::cos(a0), 0.05*std::sin(a0), 0.04);
        const point q1(0.05*std::cos(a1), 0.05*std::sin(a1), 0.04);
        tri.push_back({p0, p1, q1});
        tri.push_back({p0, q1, q0});
    }
    writeStl(dir/"cone.stl", "cone", tri.data(), tri.size());
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.5)
      + " walls { cone { type triSurface; file \"cone.stl\";"
        " material steel; } }",
        Zero,
        dir
    );
    dem::wall& wl = cloud->walls()[0];
    Random rnd(11);
    for (const bool fine : {false, true})
    {
        SCOPED_TRACE(fine ? "cells of twice the range" : "cells of the triangles' size");
        const scalar range = 2e-3;
        if (fine) wl.setSearchRange(range);
        label nFound = 0;
        for (label s = 0; s < 4000; ++s)
        {
            const point q
            (
                0.11*rnd.sample01<scalar>() - 0.055,
                0.11*rnd.sample01<scalar>() - 0.055,
                0.05*rnd.sample01<scalar>() - 0.005
            );
            // Half the points near the surface
            point c = q;
            if (s % 2)
            {
                const scalar rq = std::hypot(q.x(), q.y()) + VSMALL;
                const scalar z = min(max(q.z(), 0.0), 0.04);
                const scalar rc = 0.01 + z;
                c = point(q.x()*rc/rq, q.y()*rc/rq, z)
                  + 1.5*range*(rnd.sample01<vector>() - vector::uniform(0.5));
            }
            std::set<label> ref;
            forAll(tri, t)
            {
                label f;
                const point pt = dem::triangleClosestPoint
                (
                    c, tri[t][0], tri[t][1], tri[t][2], f
                );
                if (magSqr(pt - c) < range*range) ref.insert(t);
            }
            DynamicList<label> prims;
            wl.findCandidates(c, range, prims);
            const std::set<label> got(prims.begin(), prims.end());
            EXPECT_EQ(got.size(), size_t(prims.size())) << "listed twice";
            EXPECT_EQ(got, ref) << "at " << c.x() << " " << c.y() << " " << c.z();
            nFound += ref.size();
        }
        EXPECT_GT(nFound, 1000);
    }
    rmDir(dir);
}


// triSurfaceWall::contacts skips a triangle whose plane is farther than r
// before its closest point. Two tilted triangles meeting at a ridge
// (vertices exact in the STL's single precision), spheres whose closest
// point is at r (1 + delta) for |delta| down to 1e-15, over the faces,
// beyond the ridge and beyond the outer edges, on both sides: a contact
// is reported exactly when a triangle's closest point is nearer than r,
// at that distance
TEST(triangulatedWall, planeTestKeepsTheContactsAtTheirBoundary)
{
    const fileName dir = "demTest_triSurface";
    mkDir(dir);
    const point a(0.015625, -0.0078125, 0.03125);
    const point b(0.0625, 0.015625, 0.046875);
    const point c(0.0234375, 0.046875, 0.0078125);
    const point e(0.0703125, 0.0546875, 0.0234375);
    const FixedList<point, 3> tri[2] = {{a, b, c}, {b, e, c}};
    writeStl(dir/"ridge.stl", "ridge", tri, 2);
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.5)
      + " walls { ridge { type triSurface; file \"ridge.stl\";"
        " material steel; } }",
        Zero,
        dir
    );
    const dem::wall& wl = cloud->walls()[0];
    const scalar r = 5e-4;
    const label prims[2] = {0, 1};
    Random rnd(7);
    label nNear = 0, nTouch = 0, nApart = 0;
    for (label s = 0; s < 400; ++s)
    {
        // A point of a triangle, or past its edges (closest point on an
        // edge or vertex), and a direction away from it
        const label t = s % 2;
        scalar u = rnd.sample01<scalar>(), v = rnd.sample01<scalar>();
        if (s % 4 < 2 && u + v > 1) { u = 1 - u; v = 1 - v; }
        if (s % 4 >= 2) { u = 1.4*u - 0.2; v = 1.4*v - 0.2; }
        const point p0 =
            tri[t][0] + u*(tri[t][1] - tri[t][0]) + v*(tri[t][2] - tri[t][0]);
        vector nt = (tri[t][1] - tri[t][0]) ^ (tri[t][2] - tri[t][0]);
        nt /= mag(nt);
        const vector dir0 = (s % 8 < 4 ? 1 : -1)*nt
          + 0.3*(rnd.sample01<vector>() - vector::uniform(0.5));
        // The closest point of the surface to a point at r along it: the
        // centres are put on the line from it through that point
        const point q0 = p0 + r*dir0/mag(dir0);
        point cp = q0;
        for (const auto& T : tri)
        {
            label f;
            const point pt =
                dem::triangleClosestPoint(q0, T[0], T[1], T[2], f);
            if (mag(pt - q0) < mag(cp - q0) || cp == q0) cp = pt;
        }
        if (mag(q0 - cp) < 1e-3*r) continue;
        const vector away = (q0 - cp)/mag(q0 - cp);
        for
        (
            const scalar delta
          : {-1e-6, -1e-12, -1e-15, 0.0, 1e-15, 1e-12, 1e-9, 1e-6}
        )
        {
            // Distance r (1 + delta) to rounding: the reference decides
            const point q = cp + r*(1 + delta)*away;
            scalar dRef = GREAT;
            for (const auto& T : tri)
            {
                label f;
                const scalar dt =
                    mag(dem::triangleClosestPoint(q, T[0], T[1], T[2], f) - q);
                if (dt > VSMALL) dRef = min(dRef, dt);
            }
            DynamicList<dem::wallContactPoint> out;
            wl.contacts(q, r, prims, 2, out);
            ++nNear;
            if (dRef < r)
            {
                ++nTouch;
                ASSERT_GE(out.size(), 1) << "s " << s << " delta " << delta;
                // The same distance (an edge shared by both triangles may
                // be kept from either: its two closest points may differ
                // by a rounding)
                scalar dMin = GREAT;
                for (const auto& h : out) dMin = min(dMin, h.dist);
                EXPECT_NEAR(dMin, dRef, 1e-14*r)
                    << "s " << s << " delta " << delta;
                for (const auto& h : out) EXPECT_LT(h.dist, r);
            }
            else
            {
                ++nApart;
                EXPECT_EQ(out.size(), 0) << "s " << s << " delta " << delta;
            }
        }
    }
    // Both outcomes near the boundary, over faces, edges and vertices
    EXPECT_GT(nTouch, 800);
    EXPECT_GT(nApart, 800);
    EXPECT_GT(nNear, 3000);
    rmDir(dir);
}
