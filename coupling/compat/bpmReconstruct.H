/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::cellReconstruction

Description
    The cell vector of a face flux field, as fvc::reconstruct:
        U_c = inv(sum_f Sf Sf/|Sf|) & sum_f Sf/|Sf| phi_f
    The inverse of the geometric tensor is computed once per (static) mesh,
    cell by cell, at construction; each call only sums the flux. In the
    empty directions of 2D and 1D meshes (mesh.solutionD()) the component
    is 0.

    Why not fvc::reconstruct: with Debian's v1912 libraries it gave wrong
    cell values on the non-orthogonal O-grid of the boreholeInjection
    tutorial (the reconstruction of a uniform field off by 5.4 % in one
    cell, an interstitial velocity of 47 m/s where Darcy's law gives
    0.02 m/s), while the same formula written out here is exact to
    round-off on every cell. The cause (found 2026-12-18): fvc::reconstruct
    is inv(T) & tmp<volVectorField>, and a field product `tensor &
    tmp<vector>` re-uses the tmp's storage for its result while its loop
    reads and writes through __restrict__ pointers (ListLoopM.H): the
    compiler may store the x component before the y and z components have
    read the old x. Where T (or a cell's rTU) is diagonal nothing is mixed
    and the result is right, which is why only the O-grid's skewed cells
    (and, in permeablePEqn.H, a crack's anisotropic rTU) showed it, and
    why it came and went with inlining. bpmFoam never passes a tmp as
    the vector of a tensor product (permeablePEqn.H, permeableUEqn.H).

Usage
    \verbatim
    const bpm::cellReconstruction cellReconstruct(mesh);
    U = HbyA + rAU*cellReconstruct((phiForces - pEqn.flux()/nf)/rAUf);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef bpmReconstruct_H
#define bpmReconstruct_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                     Class cellReconstruction Declaration
\*---------------------------------------------------------------------------*/

class cellReconstruction
{
    // Private Data

        const fvMesh& mesh_;

        //- Unit face normals
        const surfaceVectorField SfHat_;

        //- Per cell inv(sum_f Sf Sf/|Sf|), 0 in the empty directions
        tensorField invT_;


public:

    // Constructors

        //- The inverse tensors of a static mesh
        explicit cellReconstruction(const fvMesh& mesh)
        :
            mesh_(mesh),
            SfHat_(mesh.Sf()/mesh.magSf()),
            invT_(mesh.nCells())
        {
            const volTensorField T(fvc::surfaceSum(SfHat_*mesh.Sf()));

            // Empty directions have no faces: their row and column of T
            // are 0; invert with 1 on the diagonal there, then zero it
            const Vector<label>& solutionD = mesh.solutionD();
            tensor emptyDiag(Zero);
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (solutionD[d] < 0)
                {
                    emptyDiag(d, d) = 1;
                }
            }

            forAll(invT_, celli)
            {
                invT_[celli] = inv(T[celli] + emptyDiag) - emptyDiag;
            }
        }


    // Member Operators

        //- The cell vectors of the flux ssf
        tmp<volVectorField> operator()(const surfaceScalarField& ssf) const
        {
            const volVectorField b(fvc::surfaceSum(SfHat_*ssf));

            tmp<volVectorField> tresult
            (
                new volVectorField
                (
                    IOobject
                    (
                        "reconstruct(" + ssf.name() + ')',
                        ssf.instance(),
                        mesh_,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE,
                        false
                    ),
                    mesh_,
                    dimensioned<vector>(b.dimensions()/dimArea, Zero),
                    extrapolatedCalculatedFvPatchField<vector>::typeName
                )
            );
            volVectorField& result = tresult.ref();

            forAll(result, celli)
            {
                result[celli] = invT_[celli] & b[celli];
            }
            result.correctBoundaryConditions();

            return tresult;
        }

        tmp<volVectorField> operator()
        (
            const tmp<surfaceScalarField>& tssf
        ) const
        {
            tmp<volVectorField> tresult(operator()(tssf()));
            tssf.clear();
            return tresult;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

#endif

// ************************************************************************* //
