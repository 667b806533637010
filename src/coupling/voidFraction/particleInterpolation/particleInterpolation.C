#include "particleInterpolation.H"
#include "voidFractionModel.H"
#include "tetIndices.H"
#include "fvcGrad.H"

namespace
{
//- Barycentric coordinates of x in the tetrahedron (a, b, c, d), as
//- tetrahedron::pointToBarycentric (the same system, solved by Cramer's
//- rule with one division)
inline Foam::barycentric toBarycentric
(
    const Foam::point& a,
    const Foam::point& b,
    const Foam::point& c,
    const Foam::point& d,
    const Foam::point& x
)
{
    using namespace Foam;
    const vector e0(a - d);
    const vector e1(b - d);
    const vector e2(c - d);
    const vector r(x - d);
    const vector n0(e1 ^ e2);
    const scalar det = e0 & n0;
    if (mag(det) < SMALL)
    {
        // Degenerate, as tetrahedron::pointToBarycentric
        return barycentric(0.25, 0.25, 0.25, 0.25);
    }
    const scalar inv = 1/det;
    const scalar b0 = (r & n0)*inv;
    const scalar b1 = (r & (e2 ^ e0))*inv;
    const scalar b2 = (r & (e0 ^ e1))*inv;
    return barycentric(b0, b1, b2, 1 - (b0 + b1 + b2));
}
}

Foam::particleInterpolation::particleInterpolation
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    scheme_(dict.getOrDefault<word>("interpolation", "cell")),
    nOutside_(0)
{
    if (scheme_ != "cell" && scheme_ != "cellPoint")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown interpolation " << scheme_
            << " (valid: cell, cellPoint)" << exit(FatalIOError);
    }
    if (scheme_ == "cellPoint")
    {
        // The tetrahedron decomposition's base points, as
        // interpolationCellPoint
        (void)mesh_.tetBasePtIs();
    }
}


void Foam::particleInterpolation::findTet
(
    const point& x,
    const label celli,
    tetIndices& best,
    triFace& tri,
    barycentric& b
) const
{
    const cell& cFaces = mesh_.cells()[celli];
    const point& C = mesh_.cellCentres()[celli];
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const pointField& pts = mesh_.points();

    // The face of the pyramid containing x: the largest fraction of the
    // way from the centre to the face's plane (the sign of S_f cancels)
    label first = 0;
    scalar lambdaMax = -GREAT;
    forAll(cFaces, k)
    {
        const label f = cFaces[k];
        const scalar lambda = ((x - C) & Sf[f])/((Cf[f] - C) & Sf[f]);
        if (lambda > lambdaMax)
        {
            lambdaMax = lambda;
            first = k;
        }
    }

    // Its tetrahedra first, then all (the one with the largest smallest
    // coordinate, >= 0 inside)
    scalar mBest = -GREAT;
    for (label pass = 0; pass < 2 && mBest < 0; ++pass)
    {
        forAll(cFaces, k)
        {
            if ((pass == 0) != (k == first)) continue;
            const label facei = cFaces[k];
            const label nTets = mesh_.faces()[facei].size() - 2;
            for (label tetPti = 1; tetPti <= nTets; ++tetPti)
            {
                const tetIndices tetIs(celli, facei, tetPti);
                const triFace t(tetIs.faceTriIs(mesh_));
                const barycentric bk =
                    toBarycentric(C, pts[t[0]], pts[t[1]], pts[t[2]], x);
                const scalar m = cmptMin(bk);
                if (m > mBest)
                {
                    mBest = m;
                    b = bk;
                    best = tetIs;
                    tri = t;
                }
            }
            if (pass == 1 && mBest >= 0)
            {
                break;
            }
        }
    }
}


bool Foam::particleInterpolation::isTetOf
(
    const label facei,
    const label tetPti,
    const label celli
) const
{
    return
        facei >= 0 && facei < mesh_.nFaces()
     && (
            mesh_.faceOwner()[facei] == celli
         || (
                mesh_.isInternalFace(facei)
             && mesh_.faceNeighbour()[facei] == celli
            )
        )
     && tetPti >= 1 && tetPti <= mesh_.faces()[facei].size() - 2;
}


Foam::label Foam::particleInterpolation::setPositions
(
    dem::particleStore& p
)
{
    const label n = p.nOwned();
    cell_.setSize(n);
    nOutside_ = 0;
    const bool cellPoint = (scheme_ == "cellPoint");
    label* tetFace = nullptr;
    label* tetPt = nullptr;
    label* tetCell = nullptr;
    label* tetTri[3] = {nullptr, nullptr, nullptr};
    if (cellPoint)
    {
        tri_.setSize(n);
        coordinates_.setSize(n);
        // Cell-local labels: not migrated
        if (!p.findField("tetFace"))
        {
            p.addField<label>("tetFace", "", 0, -1);
            p.addField<label>("tetPt", "", 0, -1);
            p.addField<label>("tetCell", "", 0, -1);
            for (const char* name : {"tetPoint0", "tetPoint1", "tetPoint2"})
            {
                p.addField<label>(name, "", 0, -1);
            }
        }
        tetFace = p.field<label>("tetFace").data();
        tetPt = p.field<label>("tetPt").data();
        tetCell = p.field<label>("tetCell").data();
        tetTri[0] = p.field<label>("tetPoint0").data();
        tetTri[1] = p.field<label>("tetPoint1").data();
        tetTri[2] = p.field<label>("tetPoint2").data();
    }
    const label* cell = voidFractionModel::cells(p);
    const vector* x = p.x();
    const vectorField& C = mesh_.cellCentres();
    const pointField& pts = mesh_.points();
    for (label i = 0; i < n; ++i)
    {
        const label celli = cell[i];
        cell_[i] = celli;
        if (celli < 0)
        {
            ++nOutside_;
            continue;
        }
        if (!cellPoint) continue;

        // The last tetrahedron if it still holds the point: its face
        // points kept if it was found in this cell, else (the particle
        // changed cell across the tetrahedron's face) from the face
        bool haveTri = (tetCell[i] == celli);
        triFace t;
        if (haveTri)
        {
            t = triFace(tetTri[0][i], tetTri[1][i], tetTri[2][i]);
        }
        else if (isTetOf(tetFace[i], tetPt[i], celli))
        {
            t = tetIndices(celli, tetFace[i], tetPt[i]).faceTriIs(mesh_);
            haveTri = true;
        }
        if (haveTri)
        {
            const barycentric b =
                toBarycentric(C[celli], pts[t[0]], pts[t[1]], pts[t[2]], x[i]);
            if (cmptMin(b) >= 0)
            {
                tri_[i] = t;
                coordinates_[i] = b;
                if (tetCell[i] != celli)
                {
                    tetCell[i] = celli;
                    for (label k = 0; k < 3; ++k) tetTri[k][i] = t[k];
                }
                continue;
            }
        }
        tetIndices tetIs;
        findTet(x[i], celli, tetIs, tri_[i], coordinates_[i]);
        tetFace[i] = tetIs.face();
        tetPt[i] = tetIs.tetPt();
        tetCell[i] = celli;
        for (label k = 0; k < 3; ++k) tetTri[k][i] = tri_[i][k];
    }
    return nOutside_;
}


Foam::label Foam::particleInterpolation::interpolateGradient
(
    const volScalarField& field,
    List<vector>& values
) const
{
    const tmp<volVectorField> tgrad(fvc::grad(field));
    return interpolate(tgrad(), values);
}


Foam::label Foam::particleInterpolation::interpolateGradient
(
    const volScalarField& field,
    vector* values
) const
{
    const tmp<volVectorField> tgrad(fvc::grad(field));
    return interpolate(tgrad(), values);
}
