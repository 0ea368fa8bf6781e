/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpmCompat

Description
    The OpenFOAM calls of bpmFoam that differ between OpenFOAM releases,
    in one place. Written for ESI OpenFOAM v1912 (Debian 12); a later ESI
    release (or the Foundation's line) should need edits here only.

    Covered:
    - the API macro (OPENFOAM=1912 from wmake's GFLAGS)
    - reading an enumeration keyword with the list of valid words on error
      (Foam::Enum in ESI >= v1806; NamedEnum elsewhere)
    - the pattern-matching sub-dictionary search (findDict since v1812)
    - the postProcessing table writer (functionObjects::writeFile; its
      constructor and stream handling changed in v2006/v2106)
    - the iteration over a dictionary's sub-dictionaries

\*---------------------------------------------------------------------------*/

#ifndef bpmFoamCompat_H
#define bpmFoamCompat_H

#include "dictionary.H"
#include "Enum.H"
#include "writeFile.H"
#include "Time.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifndef OPENFOAM
    #error "bpmFoam needs ESI OpenFOAM (the OPENFOAM=<api> macro is not set)"
#endif

//- The OpenFOAM API the code is compiled against (e.g. 1912)
#define BPMFOAM_OPENFOAM_API OPENFOAM

#if (OPENFOAM < 1912)
    #error "bpmFoam needs ESI OpenFOAM v1912 or newer"
#endif

namespace Foam
{
namespace bpmCompat
{

// * * * * * * * * * * * * * * * * Typedefs  * * * * * * * * * * * * * * * * //

//- Names <-> values of an enumeration
template<class EnumType>
using enumNames = Foam::Enum<EnumType>;

//- Base class of the postProcessing/ table writers
using writeFile = Foam::functionObjects::writeFile;


// * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * * //

//- Read an enumeration keyword; FatalIOError naming the file, the keyword
//  and the list of valid words when it is missing or unknown
template<class EnumType>
inline EnumType getEnum
(
    const enumNames<EnumType>& names,
    const word& keyword,
    const dictionary& dict
)
{
    // Enum::get names the file and the valid words but not the keyword
    const entry* eptr = dict.findEntry(keyword, keyType::LITERAL);
    if (eptr && eptr->isStream())
    {
        const word value(eptr->get<word>());
        if (!names.found(value))
        {
            FatalIOErrorInFunction(eptr->stream())
                << "Entry '" << keyword << "' in dictionary " << dict.name()
                << " has value '" << value << "'; expected one of "
                << flatOutput(names.names()) << nl
                << exit(FatalIOError);
        }
    }

    return names.get(keyword, dict);
}

//- As getEnum, with a default when the keyword is absent
template<class EnumType>
inline EnumType getEnumOrDefault
(
    const enumNames<EnumType>& names,
    const word& keyword,
    const dictionary& dict,
    const EnumType deflt
)
{
    if (dict.found(keyword, keyType::LITERAL))
    {
        return getEnum(names, keyword, dict);
    }
    return deflt;
}

//- The sub-dictionary whose keyword (or regular expression, "z.*")
//  matches name, or nullptr
inline const dictionary* findDict(const dictionary& dict, const word& name)
{
    return dict.findDict(name, keyType::REGEX);
}

//- The keywords of the sub-dictionaries of dict, in input order
inline wordList subDictNames(const dictionary& dict)
{
    DynamicList<word> names(dict.size());
    for (const entry& e : dict)
    {
        if (e.isDict())
        {
            names.append(e.keyword());
        }
    }
    return wordList(std::move(names));
}

//- Before a table writer's construction: the table
//  postProcessing/<prefix>/<start time>/<name>.dat that an earlier run from
//  the same start time left (a second restart from the same write, after
//  a kill, say; or a run repeated without cleaning) is superseded by this
//  run's. It is moved to <name>.dat.superseded, with a message: otherwise
//  writeFile would write this run's rows to <name>_<time>.dat beside it,
//  where the restart's readers (injectionTable::readEarlierRows) do not
//  look. Master only; returns prefix, for the writeFile constructor.
inline fileName supersedeTable
(
    const Time& runTime,
    const fileName& prefix,
    const word& name,
    const bool active = true
)
{
    if (active && Pstream::master())
    {
        const fileName table
        (
            runTime.globalPath()/"postProcessing"/prefix
           /Time::timeName(runTime.timeToUserTime(runTime.startTime().value()))
           /(name + ".dat")
        );
        if (isFile(table))
        {
            const fileName old(table + ".superseded");
            rm(old);
            mv(table, old);
            Info<< "Table " << table << " of an earlier run from this start"
                << " time superseded (moved to " << old.name() << ")" << endl;
        }
    }
    return prefix;
}


} // End namespace bpmCompat
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
