/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

template<class Predicate>
Foam::scalar Foam::bpm::getChecked
(
    const dictionary& dict,
    const word& keyword,
    const Predicate& valid,
    const char* expected
)
{
    const scalar value = dict.get<scalar>(keyword);

    if (!valid(value) || !(mag(value) <= maxMagnitude))
    {
        invalidEntry(dict, keyword, value, boundedExpectation(expected));
    }

    return value;
}


template<class Predicate>
Foam::scalar Foam::bpm::getCheckedOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const Predicate& valid,
    const char* expected
)
{
    const scalar value = dict.getOrDefault<scalar>(keyword, deflt);

    if (!valid(value) || !(mag(value) <= maxMagnitude))
    {
        invalidEntry(dict, keyword, value, boundedExpectation(expected));
    }

    return value;
}


// ************************************************************************* //
