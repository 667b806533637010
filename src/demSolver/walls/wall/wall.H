/*---------------------------------------------------------------------------*\
Class
    Foam::dem::wall

Description
    Base class of the DEM walls (run-time selectable by each wall's type).

    A wall has a material (a wallMaterials entry, or a phase), may translate
    with a prescribed velocity [m/s], and exists only for
    activeFrom <= t < activeUntil [s]: a hopper's outlet gate is a wall with
    activeUntil at the opening time, or with openWhen at the step its bed
    has settled (wallRelease). Geometry is queried in the wall's rest
    frame: the query point is shifted by the accumulated displacement.

    A wall is made of primitives (a plane: one; a triangulated surface:
    its triangles). Contacts are reported per geometric feature (face, edge
    or vertex), each with a key unique within the wall that identifies its
    tangential history.

Usage
    \table
        Property    | Description                    | Required | Default
        type        | plane or triSurface            | yes      |
        material    | wall material or phase name    | yes      |
        velocity    | translation velocity [m/s]     | no       | (0 0 0)
        activeFrom  | time the wall appears [s]      | no       | -inf
        activeUntil | time the wall disappears [s]   | no       | +inf
        openWhen    | disappear once settled (wallRelease) | no | none
    \endtable

SourceFiles
    wall.C
    wallNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_wall_H
#define dem_wall_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "DynamicList.H"
#include "boundBox.H"
#include "fileName.H"

namespace Foam
{
namespace dem
{

class materialTable;

//- One contact between a sphere and a wall feature
struct wallContactPoint
{
    //- Closest point on the wall [m]
    vector p;
    //- Unit normal from the sphere centre towards the wall
    vector n;
    //- Signed distance of the centre from the wall [m] (overlap r - dist)
    scalar dist;
    //- Feature key, unique within the wall
    label key;
};


class wall
{
protected:

    word name_;
    label material_;
    vector velocity_;
    scalar activeFrom_;
    scalar activeUntil_;
    vector displacement_;

public:

    TypeName("wall");

    declareRunTimeSelectionTable
    (
        autoPtr,
        wall,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const fileName& surfaceDir,
            const materialTable& materials
        ),
        (name, dict, surfaceDir, materials)
    );

    wall
    (
        const word& name,
        const dictionary& dict,
        const materialTable& materials
    );

    //- Select by the dictionary's type; STL files are found in surfaceDir
    static autoPtr<wall> New
    (
        const word& name,
        const dictionary& dict,
        const fileName& surfaceDir,
        const materialTable& materials
    );

    virtual ~wall() = default;

    const word& name() const { return name_; }
    label material() const { return material_; }
    const vector& velocity() const { return velocity_; }
    const vector& displacement() const { return displacement_; }
    bool active(const scalar t) const
    {
        return t >= activeFrom_ && t < activeUntil_;
    }
    scalar activeFrom() const { return activeFrom_; }
    scalar activeUntil() const { return activeUntil_; }

    //- The wall disappears at t (a wallRelease's opening, a restart)
    void setActiveUntil(const scalar t) { activeUntil_ = t; }

    //- Advance the prescribed motion
    void move(const scalar dt) { displacement_ += velocity_*dt; }

    //- Set the displacement (restart)
    void setDisplacement(const vector& d) { displacement_ = d; }

    //- Bounding box in the current position
    virtual boundBox bounds() const = 0;

    //- Largest search range the cloud will ask for (tunes the search)
    virtual void setSearchRange(const scalar range) {}

    //- Append the primitives within range of point c
    virtual void findCandidates
    (
        const point& c,
        const scalar range,
        DynamicList<label>& prims
    ) const = 0;

    //- True if the wall has a side no particle can reach (a plane: the
    //- side its normal points away from)
    virtual bool oneSided() const { return false; }

    //- True if the sphere (c, r) lies wholly on that side: no contact
    //- pushes it back (only a oneSided wall has one)
    virtual bool behind(const point&, const scalar) const { return false; }

    //- Append the indices of the spheres (c[i], d[i]/2), i < n, that lie
    //- wholly behind the wall (one pass over all particles)
    virtual void findBehind
    (
        const point*,
        const scalar*,
        const label,
        DynamicList<label>&
    ) const
    {}

    //- Append the contacts of a sphere (c, r) with the given primitives,
    //- one per touched feature (no double counting at edges and vertices)
    virtual void contacts
    (
        const point& c,
        const scalar r,
        const label* prims,
        const label nPrims,
        DynamicList<wallContactPoint>& out
    ) const = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
