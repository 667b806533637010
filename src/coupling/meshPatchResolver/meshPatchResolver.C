#include "meshPatchResolver.H"
#include "demDictRead.H"
#include "SubField.H"
#include "PstreamReduceOps.H"
#include "ListListOps.H"
#include <algorithm>

Foam::label Foam::meshPatchResolver::planarPatch
(
    const word& name,
    const dictionary& context,
    point& centre,
    vector& normal
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const label patchi = pbm.findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(context)
            << "No mesh patch '" << name << "'; the mesh has "
            << pbm.names() << exit(FatalIOError);
    }
    const polyPatch& pp = pbm[patchi];
    // In parallel: the patch of all processors (a processor may hold none
    // of its faces)
    if (returnReduce(pp.size(), sumOp<label>()) == 0)
    {
        FatalIOErrorInFunction(context)
            << "Mesh patch '" << name << "' has no faces" << exit(FatalIOError);
    }
    vector area(Zero);
    centre = Zero;
    scalar magArea = 0;
    forAll(pp, facei)
    {
        area += pp.faceAreas()[facei];
        const scalar a = mag(pp.faceAreas()[facei]);
        centre += a*pp.faceCentres()[facei];
        magArea += a;
    }
    reduce(area, sumOp<vector>());
    reduce(centre, sumOp<vector>());
    reduce(magArea, sumOp<scalar>());
    centre /= magArea;
    normal = area/(mag(area) + VSMALL);
    forAll(pp, facei)
    {
        const vector nf = pp.faceAreas()[facei]/mag(pp.faceAreas()[facei]);
        if (mag(area) < (1 - 1e-6)*magArea || (nf & normal) < 1 - 1e-6)
        {
            FatalIOErrorInFunction(context)
                << "Mesh patch '" << name << "' is not planar: the DEM "
                << "needs a planar patch here" << exit(FatalIOError);
        }
    }
    return patchi;
}


Foam::List<Foam::point> Foam::meshPatchResolver::hull
(
    const label patchi,
    const vector& normal
) const
{
    // Monotone chain in a plane basis (e1, e2) with e1 x e2 = normal
    // The points of every processor's part of the patch
    List<pointField> procPts(Pstream::nProcs());
    procPts[Pstream::myProcNo()] = mesh_.boundaryMesh()[patchi].localPoints();
    Pstream::gatherList(procPts);
    Pstream::scatterList(procPts);
    const pointField pts
    (
        ListListOps::combine<pointField>(procPts, accessOp<pointField>())
    );
    vector e1 = (mag(normal.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0));
    e1 -= (e1 & normal)*normal;
    e1 /= mag(e1);
    const vector e2 = normal ^ e1;
    const point o = pts[0];
    std::vector<std::pair<scalar, scalar>> uv(pts.size());
    forAll(pts, i)
    {
        uv[i] = {(pts[i] - o) & e1, (pts[i] - o) & e2};
    }
    std::sort(uv.begin(), uv.end());
    uv.erase(std::unique(uv.begin(), uv.end()), uv.end());
    auto cross = [](const auto& a, const auto& b, const auto& c)
    {
        return (b.first - a.first)*(c.second - a.second)
             - (b.second - a.second)*(c.first - a.first);
    };
    std::vector<std::pair<scalar, scalar>> h(2*uv.size());
    size_t k = 0;
    for (size_t i = 0; i < uv.size(); ++i)
    {
        while (k >= 2 && cross(h[k - 2], h[k - 1], uv[i]) <= 0) --k;
        h[k++] = uv[i];
    }
    for (size_t i = uv.size() - 1, t = k + 1; i > 0; --i)
    {
        while (k >= t && cross(h[k - 2], h[k - 1], uv[i - 1]) <= 0) --k;
        h[k++] = uv[i - 1];
    }
    List<point> poly(label(k) - 1);
    forAll(poly, i)
    {
        poly[i] = o + h[i].first*e1 + h[i].second*e2;
    }
    return poly;
}


void Foam::meshPatchResolver::checkReachable
(
    const word& name,
    const dictionary& outlet
) const
{
    if (outlet.get<word>("type") != "plane") return;
    const point p0(outlet.get<point>("point"));
    vector n(outlet.get<vector>("normal"));
    n /= mag(n) + VSMALL;
    const boundBox& bb = mesh_.bounds();
    scalar beyond = -GREAT;
    const pointField corners(bb.points());
    for (const point& c : corners)
    {
        beyond = max(beyond, (c - p0) & n);
    }
    // A plane on the mesh boundary is reached by particles leaving it
    if (beyond < -1e-6*mag(bb.span()))
    {
        FatalIOErrorInFunction(outlet)
            << "Outlet '" << name << "' cannot be reached: the whole mesh "
            << bb << " lies on the inner side of its plane through " << p0
            << " with normal " << n << exit(FatalIOError);
    }
}


Foam::dictionary Foam::meshPatchResolver::resolve
(
    const dictionary& demDict
) const
{
    dictionary dict(demDict);
    if (dict.found("injection"))
    {
        dictionary& inj = dict.subDict("injection");
        for (entry& e : inj)
        {
            if (!e.isDict() || !e.dict().isDict("patch")) continue;
            dictionary& pd = e.dict().subDict("patch");
            if (pd.getOrDefault<word>("type", "") != "meshPatch") continue;
            dem::checkKeywords(pd, wordList({"type", "patch"}));
            point c;
            vector n;
            const label patchi = planarPatch(pd.get<word>("patch"), pd, c, n);
            // Into the domain: the hull ordered about the inward normal
            const List<point> poly(hull(patchi, -n));
            dictionary resolved;
            resolved.add("type", word("polygon"));
            resolved.add("points", poly);
            pd = resolved;
        }
    }
    if (dict.found("outlets"))
    {
        dictionary& outs = dict.subDict("outlets");
        for (entry& e : outs)
        {
            if (!e.isDict()) continue;
            dictionary& od = e.dict();
            if (od.getOrDefault<word>("type", "") == "meshPatch")
            {
                point c;
                vector n;
                planarPatch(od.get<word>("patch"), od, c, n);
                od.remove("patch");
                od.set("type", word("plane"));
                od.set("point", c);
                od.set("normal", n);
            }
            checkReachable(e.keyword(), od);
        }
    }
    return dict;
}
