/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "couplingProperties.H"
#include "Time.H"
#include "couplingParticles.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::couplingProperties::couplingProperties(const objectRegistry& obr)
:
    IOdictionary
    (
        IOobject
        (
            "couplingProperties",
            obr.time().constant(),
            obr,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    ),
    fluid_(false),
    evolveParticles_(true),
    interpolation_("cell")
{
    if (headerOk())
    {
        fluid_ = getOrDefault<Switch>("fluid", true);
    }
    evolveParticles_ = getOrDefault<Switch>("evolveParticles", true);

    // Checked here, before anything is computed or written
    interpolation_ = couplingParticles::interpolationScheme(*this);
}


// ************************************************************************* //
