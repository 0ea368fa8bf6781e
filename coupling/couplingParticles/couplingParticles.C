/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "couplingParticles.H"
#include "demConversions.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

const Foam::wordList& Foam::bpm::couplingParticles::interpolationSchemes()
{
    static const wordList names({"cell", "cellPoint"});
    return names;
}


Foam::word Foam::bpm::couplingParticles::interpolationScheme
(
    const dictionary& couplingDict
)
{
    const entry* eptr =
        couplingDict.findEntry("interpolation", keyType::LITERAL);

    if (!eptr)
    {
        return "cell";
    }

    const word scheme(eptr->isStream() ? eptr->get<word>() : word::null);

    if (!interpolationSchemes().found(scheme))
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'interpolation' in " << couplingDict.name()
            << " is '" << scheme << "'; expected one of "
            << flatOutput(interpolationSchemes()) << nl
            << exit(FatalIOError);
    }

    return scheme;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::bpm::couplingParticles::locate
(
    const point& p,
    const label hint
)
{
    if (hint >= 0)
    {
        if (mesh_.pointInCell(p, hint))
        {
            ++nHint_;
            return hint;
        }

        for (const label nbr : mesh_.cellCells()[hint])
        {
            if (mesh_.pointInCell(p, nbr))
            {
                ++nNeighbour_;
                return nbr;
            }
        }
    }

    ++nSearch_;

    // Most particles outside the mesh are outside its bounding box too
    const label celli = bounds_.contains(p) ? mesh_.findCell(p) : -1;
    if (celli < 0)
    {
        ++nOutside_;
    }
    return celli;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::couplingParticles::couplingParticles(const fvMesh& mesh)
:
    mesh_(mesh),
    bounds_(mesh.points(), false),
    world_(nullptr),
    nOwn_(0),
    nHint_(0),
    nNeighbour_(0),
    nSearch_(0),
    nOutside_(0),
    cellPointWeightsValid_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::couplingParticles::keepLowestProcessor(labelList& cells)
{
    if (!Pstream::parRun())
    {
        return;
    }

    labelList owner(cells.size(), labelMax);
    forAll(cells, i)
    {
        if (cells[i] >= 0)
        {
            owner[i] = Pstream::myProcNo();
        }
    }
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);

    forAll(cells, i)
    {
        if (owner[i] != Pstream::myProcNo())
        {
            cells[i] = -1;
        }
    }
}


void Foam::bpm::couplingParticles::update
(
    const dem::CouplingView& particles
)
{
    const label n = label(particles.size);
    if (!world_)
    {
        nOwn_ = n;
    }

    id_.setSize(n);
    x_.setSize(n);
    v_.setSize(n);
    d_.setSize(n);
    V_.setSize(n);
    cell_.setSize(n);

    constexpr scalar pi = constant::mathematical::pi;

    for (label i = 0; i < n; ++i)
    {
        x_[i] = toFoam(particles.x[i]);
        v_[i] = toFoam(particles.v[i]);
        d_[i] = 2*particles.radius[i];
        V_[i] = pi/6*d_[i]*d_[i]*d_[i];
        id_[i] = label(particles.id[i]);
        const auto iter = lastCell_.cfind(label(particles.id[i]));
        cell_[i] = locate(x_[i], iter.found() ? *iter : -1);
    }

    cellPointWeightsValid_ = false;
    // In parallel a particle on a processor face may be found by two
    // processors: the lowest-numbered one couples it
    keepLowestCopy(cell_);

    lastCell_.clear();
    lastCell_.resize(2*n);
    for (label i = 0; i < n; ++i)
    {
        if (cell_[i] >= 0)
        {
            lastCell_.insert(label(particles.id[i]), cell_[i]);
        }
    }
}


void Foam::bpm::couplingParticles::update(const dem::World& world)
{
    world_ = world.decomposed() ? &world : nullptr;
    nOwn_ = label(world.nOwned());
    update(world.couplingView());
}


void Foam::bpm::couplingParticles::keepLowestCopy(labelList& cells) const
{
    if (!world_)
    {
        keepLowestProcessor(cells);
        return;
    }
    const scalar me = Pstream::myProcNo();
    std::vector<double> lowest(cells.size());
    forAll(cells, i)
    {
        lowest[i] = cells[i] >= 0 ? me : GREAT;
    }
    world_->minOverCopies(lowest);
    forAll(cells, i)
    {
        if (lowest[i] != me)
        {
            cells[i] = -1;
        }
    }
}


namespace
{

//- The replicated DEM's sum of a per-particle list over the processors,
//  computed on the master and sent to all: the same bits on every one
template<class Type>
void sumOverProcessorLists(Foam::List<Type>& values)
{
    if (Foam::Pstream::parRun())
    {
        Foam::Pstream::listCombineGather(values, Foam::plusEqOp<Type>());
        Foam::Pstream::listCombineScatter(values);
    }
}

} // End anonymous namespace


void Foam::bpm::couplingParticles::sumOverCopies(scalarField& values) const
{
    if (!world_)
    {
        sumOverProcessorLists(values);
        return;
    }
    std::vector<double> a(values.begin(), values.end());
    world_->sumOverCopies(a);
    std::copy(a.begin(), a.end(), values.begin());
}


void Foam::bpm::couplingParticles::sumOverCopies(labelList& values) const
{
    if (!world_)
    {
        sumOverProcessorLists(values);
        return;
    }
    scalarField a(values.size());
    forAll(values, i)
    {
        a[i] = values[i];
    }
    sumOverCopies(a);
    forAll(values, i)
    {
        values[i] = label(std::lround(a[i]));
    }
}


void Foam::bpm::couplingParticles::sumOverCopies(vectorField& values) const
{
    if (!world_)
    {
        sumOverProcessorLists(values);
        return;
    }
    std::vector<dem::Vec3> a(values.size());
    forAll(values, i)
    {
        a[i] = toDem(values[i]);
    }
    world_->sumOverCopies(a);
    forAll(values, i)
    {
        values[i] = toFoam(a[i]);
    }
}


void Foam::bpm::couplingParticles::writeForces
(
    const vectorField& force,
    const dem::CouplingView& particles
) const
{
    if (force.size() != x_.size() || label(particles.size) != x_.size())
    {
        FatalErrorInFunction
            << force.size() << " forces for " << x_.size()
            << " coupled and " << label(particles.size)
            << " DEM particles: the DEM changed between update and"
            << " writeForces" << exit(FatalError);
    }
    if (particles.size > 0 && !particles.fluidForce)
    {
        FatalErrorInFunction
            << "A read-only DEM view (of a const World) cannot take the"
            << " fluid forces" << exit(FatalError);
    }

    if (!Pstream::parRun())
    {
        forAll(force, i)
        {
            particles.fluidForce[i] =
                cell_[i] >= 0 ? toDem(force[i]) : dem::Vec3{0, 0, 0};
        }
        return;
    }

    // Parallel: force is the sum over the processors (sumOverProcessors),
    // the same on every processor, so every copy of the DEM gets the same
    // forces
    forAll(force, i)
    {
        particles.fluidForce[i] = toDem(force[i]);
    }
}


void Foam::bpm::couplingParticles::sumOverProcessors
(
    vectorField& force,
    scalarField& beta
) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    sumOverCopies(force);
    sumOverCopies(beta);
}


const Foam::PtrList<Foam::cellPointWeight>&
Foam::bpm::couplingParticles::cellPointWeights() const
{
    if (!cellPointWeightsValid_)
    {
        cellPointWeights_.clear();
        cellPointWeights_.setSize(x_.size());
        forAll(cell_, i)
        {
            if (cell_[i] >= 0)
            {
                cellPointWeights_.set
                (
                    i,
                    new cellPointWeight(mesh_, x_[i], cell_[i])
                );
            }
        }
        cellPointWeightsValid_ = true;
    }
    return cellPointWeights_;
}


Foam::scalar Foam::bpm::couplingParticles::volumeInside() const
{
    scalar sum = 0;
    forAll(cell_, i)
    {
        if (cell_[i] >= 0)
        {
            sum += V_[i];
        }
    }
    return sum;
}


Foam::label Foam::bpm::couplingParticles::nInside() const
{
    label n = 0;
    for (const label celli : cell_)
    {
        if (celli >= 0)
        {
            ++n;
        }
    }
    return n;
}


void Foam::bpm::couplingParticles::report(Ostream& os) const
{
    // Totals over the processors (each particle is coupled by one); each
    // particle once: the replicated DEM's lists are the same on every
    // processor, the decomposed DEM's own particles are not
    const label nParticles =
        world_ ? returnReduce(nOwn_, sumOp<label>()) : size();
    os  << "Coupling: " << returnReduce(nInside(), sumOp<label>()) << " of "
        << nParticles << " particles in the mesh, volume "
        << returnReduce(volumeInside(), sumOp<scalar>())
        << " m^3; located (cumulative) "
        << returnReduce(nHint_, sumOp<label>()) << " in the previous cell, "
        << returnReduce(nNeighbour_, sumOp<label>()) << " in a neighbour, "
        << returnReduce(nSearch_, sumOp<label>()) << " by search ("
        << returnReduce(nOutside_, sumOp<label>())
        << " outside a processor's mesh)" << endl;
}


// ************************************************************************* //
