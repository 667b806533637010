/*---------------------------------------------------------------------------*\
Class
    Foam::meshPatchResolver

Description
    Lets demProperties name mesh patches where the DEM engine (which knows
    no mesh) needs planar geometry, and checks the case before any DEM step:

    - a massInflow with patch { type meshPatch; patch <name>; } gets the
      patch as a polygon: the convex hull of its points, oriented with the
      normal into the domain (the flow direction);
    - an outlet { type meshPatch; patch <name>; } becomes a plane outlet
      through the patch centre with the patch's outward normal;
    - a named patch must exist (the error lists the patches) and be planar
      (all face normals within 1e-6 of the mean);
    - every plane outlet must be reachable: its plane must cut the mesh or
      lie on its boundary, else no particle could ever cross it.

Usage
    \verbatim
    injection { feed { type massInflow; patch { type meshPatch; patch top; }
                       phases { ... } } }
    outlets   { bottom { type meshPatch; patch bottom; } }
    \endverbatim

SourceFiles
    meshPatchResolver.C
\*---------------------------------------------------------------------------*/
#ifndef meshPatchResolver_H
#define meshPatchResolver_H

#include "polyMesh.H"
#include "dictionary.H"

namespace Foam
{

class meshPatchResolver
{
    const polyMesh& mesh_;

    //- Index of a planar patch; its centre and outward unit normal
    label planarPatch
    (
        const word& name,
        const dictionary& context,
        point& centre,
        vector& normal
    ) const;

    //- Convex hull of the patch points, ordered about the normal
    List<point> hull(const label patchi, const vector& normal) const;

    void checkReachable(const word& name, const dictionary& outlet) const;

public:

    explicit meshPatchResolver(const polyMesh& mesh) : mesh_(mesh) {}

    //- A copy of demProperties with the mesh patches resolved; checked
    dictionary resolve(const dictionary& demDict) const;
};

} // End namespace Foam

#endif
