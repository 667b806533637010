/*---------------------------------------------------------------------------*\
Class
    Foam::kernelVoidFraction

Description
    Smoothing-kernel void fraction for particles larger than the cells
    (or whenever a smooth solid fraction is wanted): the particle's volume
    is spread over the cells near it with a truncated Gaussian,

    \f[
        w_{ik} = \frac{g(|x_k - x_i|) V_k}{\sum_m g(|x_m - x_i|) V_m},
        \qquad g(r) = \exp\left(-\frac{r^2}{2\sigma^2}\right),
        \quad r \le r_c = c\,\sigma
    \f]

    with x_k the cell centres. The normalisation per particle conserves
    the solid volume (and any spread quantity) exactly, also where the
    kernel is cut by a wall (the cut part is redistributed over the cells
    inside). The cells are found by a breadth-first walk over the mesh's
    cell-cell connectivity from the particle's cell, through cells whose
    centres are within r_c (the particle's own cell is always included, so
    a kernel narrower than the cell gives the centre model).

    This is a direct normalised kernel sum. Capecelatro & Desjardins
    (2013) use the same Gaussian, sigma = delta_f/(2 sqrt(2 ln 2)) for a
    filter width delta_f, applied as a point deposit plus an implicit
    diffusion step; Lethe's QCM integrates a sphere of chosen volume
    around the particle by quadrature. The direct sum gives the same
    smoothing without a linear solve; its cost per particle grows as
    (r_c/cell size)^3.

Usage
    \table
        Property        | Description                         | Required | Default
        type            | kernel                              | yes      |
        bandwidth       | sigma in particle diameters, (0, 10] | no      | 1
        bandwidthLength | sigma in metres, > 0 and not above the mesh's bounding-box diagonal (instead of bandwidth) | no |
        cutoff          | r_c in units of sigma, [1, 5]        | no      | 3
    \endtable

    \verbatim
    voidFraction
    {
        type        kernel;
        bandwidth   1;      // sigma = 1 d
        cutoff      3;      // kernel truncated at 3 sigma
    }
    \endverbatim

SourceFiles
    kernelVoidFraction.C
\*---------------------------------------------------------------------------*/
#ifndef kernelVoidFraction_H
#define kernelVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{

class kernelVoidFraction
:
    public voidFractionModel
{
    //- sigma per unit diameter (if > 0), else bandwidthLength_
    scalar bandwidth_;

    //- sigma in metres (if > 0)
    scalar bandwidthLength_;

    //- Cut-off radius in units of sigma
    scalar cutoff_;

    //- Visit stamps per cell and the current stamp
    labelList stamp_;
    label current_;

    //- Work list of the breadth-first walk
    DynamicList<label> queue_;

    void beginWeights() override;
    void addParticle(const point& x, const scalar d, const label celli) override;

public:

    TypeName("kernel");

    kernelVoidFraction
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const particleLocator& locator
    );

    //- Standard deviation of the kernel of a particle of diameter d
    scalar sigma(const scalar d) const
    {
        return bandwidth_ > 0 ? bandwidth_*d : bandwidthLength_;
    }

    scalar cutoff() const { return cutoff_; }
};

} // End namespace Foam

#endif
