/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "couplingParticles.H"
#include "interpolationCellPoint.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::bpm::couplingParticles::interpolate
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    const word& scheme
) const
{
    auto tvalues = tmp<Field<Type>>::New(x_.size(), Zero);
    Field<Type>& values = tvalues.ref();

    if (scheme == "cell")
    {
        // The cell value: no interpolation object (no point field)
        forAll(cell_, i)
        {
            if (cell_[i] >= 0)
            {
                values[i] = f[cell_[i]];
            }
        }
        return tvalues;
    }

    if (scheme == "cellPoint")
    {
        // The tet search once per particle and exchange, for every field
        const interpolationCellPoint<Type> interp(f);
        const PtrList<cellPointWeight>& w = cellPointWeights();
        forAll(cell_, i)
        {
            if (cell_[i] >= 0)
            {
                values[i] = interp.interpolate(w[i]);
            }
        }
        return tvalues;
    }

    autoPtr<interpolation<Type>> interp(interpolation<Type>::New(scheme, f));

    forAll(cell_, i)
    {
        if (cell_[i] >= 0)
        {
            values[i] = interp->interpolate(x_[i], cell_[i]);
        }
    }

    return tvalues;
}


// ************************************************************************* //
