/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Function
    Foam::bpm::reconstruct

Description
    The cell vector of a face flux field, as fvc::reconstruct:
        U_c = inv(sum_f Sf Sf/|Sf|) & sum_f Sf/|Sf| phi_f
    with the tensor inverted cell by cell from named (non-tmp) fields; in
    the empty directions of 2D and 1D meshes (mesh.solutionD()) the
    component is 0.

    Why not fvc::reconstruct: with Debian's v1912 libraries it gave wrong
    cell values on the non-orthogonal O-grid of the boreholeInjection
    tutorial (the reconstruction of a uniform field off by 5.4 % in one
    cell, an interstitial velocity of 47 m/s where Darcy's law gives
    0.02 m/s), while the same formula written out here is exact to
    round-off on every cell. The failure depended on the build (extra code
    elsewhere in the solver made it disappear), which points at the tmp
    re-use in inv(tmp<volTensorField>) rather than at the formula; the root
    cause was not found. On the uniform hex meshes of the other cases both
    agree.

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

inline tmp<volVectorField> reconstruct(const surfaceScalarField& ssf)
{
    const fvMesh& mesh = ssf.mesh();

    const surfaceVectorField SfHat(mesh.Sf()/mesh.magSf());
    const volTensorField T(fvc::surfaceSum(SfHat*mesh.Sf()));
    const volVectorField b(fvc::surfaceSum(SfHat*ssf));

    tmp<volVectorField> tresult
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + ssf.name() + ')',
                ssf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensioned<vector>(b.dimensions()/T.dimensions(), Zero),
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    volVectorField& result = tresult.ref();

    // Empty directions (2D and 1D cases) have no faces: their diagonal
    // entry is 0; invert with 1 there and leave that component 0
    const Vector<label>& solutionD = mesh.solutionD();
    tensor emptyDiag(Zero);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD[d] < 0)
        {
            emptyDiag(d, d) = 1;
        }
    }

    forAll(result, celli)
    {
        vector r(inv(T[celli] + emptyDiag) & b[celli]);
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solutionD[d] < 0)
            {
                r[d] = 0;
            }
        }
        result[celli] = r;
    }
    result.correctBoundaryConditions();

    return tresult;
}


inline tmp<volVectorField> reconstruct(const tmp<surfaceScalarField>& tssf)
{
    tmp<volVectorField> tresult(reconstruct(tssf()));
    tssf.clear();
    return tresult;
}

} // End namespace bpm
} // End namespace Foam

#endif

// ************************************************************************* //
