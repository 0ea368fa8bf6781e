/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm

Description
    The files the bpm utilities read beside their dictionaries, with
    OpenFOAM errors naming the file:
      readDemState   a libdem state (HDF5) into a World
      readPointsCsv  x,y,z rows (comma, semicolon, tab or blank separated;
                     '#' comments; a first line that is not numeric is a
                     header), as bpmDUI -points and bpmMicrocracks'
                     deletedBonds.csv
    Header only.

\*---------------------------------------------------------------------------*/

#ifndef bpmDemFiles_H
#define bpmDemFiles_H

#include "error.H"
#include "fileName.H"

#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- A World with default parameters, for a state to be read into
inline dem::World emptyDemWorld()
{
    return dem::World
    (
        dem::ContactParameters{}, dem::BondParameters{},
        dem::IntegrationParameters{}
    );
}


//- Read the state file into world; a FatalError names the file
inline void readDemState(dem::World& world, const fileName& file)
{
    try
    {
        dem::io::readState(world, file);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cannot read the DEM state " << file << ": " << e.what()
            << exit(FatalError);
    }
}


//- x,y,z rows of a points file; a malformed row stops with the file and
//  line number
inline std::vector<dem::Vec3> readPointsCsv(const fileName& file)
{
    std::ifstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open the points file " << file << exit(FatalError);
    }
    std::vector<dem::Vec3> points;
    std::string line;
    label lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        for (char& c : line)
        {
            if (c == ',' || c == ';' || c == '\t')
            {
                c = ' ';
            }
        }
        const auto hash = line.find('#');
        if (hash != std::string::npos)
        {
            line.erase(hash);
        }
        std::istringstream ls(line);
        double v[3];
        if (!(ls >> v[0]))
        {
            ls.clear();
            std::string word;
            if (ls >> word && !(lineNo == 1 && points.empty()))
            {
                FatalErrorInFunction
                    << "File " << file << ", line " << lineNo
                    << ": expected three numbers x y z, found '" << word
                    << "'" << exit(FatalError);
            }
            continue;   // blank, comment or header
        }
        if (!(ls >> v[1] >> v[2]))
        {
            FatalErrorInFunction
                << "File " << file << ", line " << lineNo
                << ": expected three numbers x y z" << exit(FatalError);
        }
        std::string rest;
        if (ls >> rest)
        {
            FatalErrorInFunction
                << "File " << file << ", line " << lineNo
                << ": more than three values ('" << rest << "')"
                << exit(FatalError);
        }
        points.push_back({v[0], v[1], v[2]});
    }
    return points;
}

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
