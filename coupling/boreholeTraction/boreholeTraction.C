/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "boreholeTraction.H"
#include "Map.H"
#include "syncTools.H"
#include "boreExposure.hpp"
#include "surfaceFields.H"

#include <algorithm>
#include <array>
#include <vector>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::boreholeTraction::boreholeTraction
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    patchi_(-1),
    raysPerDiameter_(16),
    axis_(Zero),
    origin_(Zero),
    e1_(Zero),
    e2_(Zero),
    sMin_(0),
    sMax_(0),
    boreRadius_(0)
{
    if (!dict.found("patch"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patch' is missing in " << dict.name() << nl
            << exit(FatalIOError);
    }
    const word patchName(dict.get<word>("patch"));
    patchi_ = mesh.boundaryMesh().findPatchID(patchName);
    if (patchi_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patch' in " << dict.name() << ": no patch "
            << patchName << " in the mesh (patches "
            << mesh.boundaryMesh().names() << ")" << nl
            << exit(FatalIOError);
    }

    raysPerDiameter_ = dict.getOrDefault<scalar>("raysPerDiameter", 16);
    if (!std::isfinite(raysPerDiameter_) || raysPerDiameter_ < 1
     || raysPerDiameter_ > 1000)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'raysPerDiameter' in " << dict.name() << " is "
            << raysPerDiameter_ << "; expected a value in [1, 1000]" << nl
            << exit(FatalIOError);
    }

    fitBore(dict);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::bpm::boreholeTraction> Foam::bpm::boreholeTraction::New
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
{
    if (!couplingDict.found("boreholeTraction"))
    {
        return nullptr;
    }
    if (!couplingDict.isDict("boreholeTraction"))
    {
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'boreholeTraction' in " << couplingDict.name()
            << " must be a dictionary { patch <name>; raysPerDiameter <n>; }"
            << nl << exit(FatalIOError);
    }
    return autoPtr<boreholeTraction>
    (
        new boreholeTraction(couplingDict.subDict("boreholeTraction"), mesh)
    );
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::bpm::boreholeTraction::fitBore
(
    const dictionary& dict
)
{
    const fvPatch& patch = mesh_.boundary()[patchi_];
    const vectorField& Sf = patch.Sf();
    const scalarField& magSf = patch.magSf();
    const vectorField& Cf = patch.Cf();

    const scalar area = gSum(magSf);
    if (!(area > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patch' in " << dict.name() << ": patch "
            << patch.name() << " has no faces" << nl << exit(FatalIOError);
    }

    // The axis: the direction the face normals avoid, the eigenvector of
    // the smallest eigenvalue of sum n n |S|
    symmTensor T(Zero);
    forAll(Sf, facei)
    {
        T += sqr(Sf[facei])/magSf[facei];
    }
    reduce(T, sumOp<symmTensor>());
    // by power iteration on tr(T) I - T, whose largest eigenvalue that is
    // (the other two of a cylinder's T are equal, where OpenFOAM's
    // eigenVectors is not reliable); from each Cartesian axis, the best
    const tensor S(tr(T)*I - T);
    vector axis(Zero);
    for (const vector& start : {vector(1, 0, 0), vector(0, 1, 0), vector(0, 0, 1)})
    {
        vector e(start);
        for (int iter = 0; iter < 200 && mag(S & e) > VSMALL; ++iter)
        {
            e = S & e;
            e /= mag(e);
        }
        if (mag(axis) == 0 || (e & (T & e)) < (axis & (T & axis)))
        {
            axis = e;
        }
    }
    axis.normalise();

    // A frame normal to it: e1 from the Cartesian axis least along it
    vector dir(1, 0, 0);
    if (mag(axis.y()) < mag(axis.x()) && mag(axis.y()) <= mag(axis.z()))
    {
        dir = vector(0, 1, 0);
    }
    else if (mag(axis.z()) < mag(axis.x()) && mag(axis.z()) < mag(axis.y()))
    {
        dir = vector(0, 0, 1);
    }
    vector e1(dir - (dir & axis)*axis);
    e1.normalise();
    const vector e2(axis ^ e1);

    // The centre: a circle through the face centres, by least squares in
    // the plane normal to the axis (Kasa: u^2 + v^2 = 2 A u + 2 B v + C,
    // linear in A, B, C; exact for a whole or a partial circle)
    const vector o0(gSum(Cf*magSf)/area);
    tensor M(Zero);
    vector b(Zero);
    forAll(Cf, facei)
    {
        const vector d(Cf[facei] - o0);
        const scalar u = d & e1, v = d & e2;
        const vector phi(2*u, 2*v, 1);
        M += magSf[facei]*(phi*phi);
        b += magSf[facei]*(u*u + v*v)*phi;
    }
    reduce(M, sumOp<tensor>());
    reduce(b, sumOp<vector>());
    const vector abc(inv(M) & b);
    const point origin(o0 + abc.x()*e1 + abc.y()*e2);
    boreRadius_ = Foam::sqrt(max(abc.z() + sqr(abc.x()) + sqr(abc.y()), 0));

    // Not a cylinder about that axis: the face centres off the circle
    scalar deviation = 0;
    forAll(Cf, facei)
    {
        const vector d(Cf[facei] - origin);
        const vector radial(d - (d & axis)*axis);
        deviation = max(deviation, mag(mag(radial) - boreRadius_));
    }
    reduce(deviation, maxOp<scalar>());
    if (!(boreRadius_ > 0) || deviation > 0.05*boreRadius_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patch' in " << dict.name() << ": patch "
            << patch.name() << " is not a cylinder (fitted radius "
            << boreRadius_ << " m, a face centre " << deviation
            << " m off it, more than 5 %)" << nl << exit(FatalIOError);
    }

    // The axial range: the patch's points
    scalar sMin = GREAT, sMax = -GREAT;
    for (const point& x : patch.patch().localPoints())
    {
        const scalar s = (x - origin) & axis;
        sMin = min(sMin, s);
        sMax = max(sMax, s);
    }
    reduce(sMin, minOp<scalar>());
    reduce(sMax, maxOp<scalar>());

    axis_ = axis;
    origin_ = origin;
    e1_ = e1;
    e2_ = e2;
    sMin_ = sMin;
    sMax_ = sMax;

    Info<< "boreholeTraction: the bore wall's traction on patch "
        << patch.name() << ": axis " << axis << " through " << origin
        << ", radius " << boreRadius_ << " m, " << sMin << " <= s <= "
        << sMax << " m, " << raysPerDiameter_
        << " rays per smallest diameter" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::boreholeTraction::addForce
(
    const couplingParticles& particles,
    const volScalarField& p,
    vectorField& force
) const
{
    namespace bx = ::bpm::correlations::boreExposure;

    // The bore's pressure: the patch's area-weighted mean
    const fvPatch& patch = mesh_.boundary()[patchi_];
    const scalar pBore =
        gSum(p.boundaryField()[patchi_]*patch.magSf())
       /gSum(patch.magSf());

    // The particles that can stop a ray: centre outside the bore, within
    // three largest diameters of its wall, axially within the rays'
    // range. Every process casts the same rays over the same particles
    // (the replicated DEM: its own; the decomposed DEM: every processor's
    // own ones, gathered); each adds the force to the particles it couples
    // (cell >= 0)
    const vectorField& x = particles.x();
    const scalarField& d = particles.d();
    const labelList& cell = particles.cell();
    const bool decomposed = particles.decomposed();
    const label nCandidates = decomposed ? particles.nOwn() : x.size();
    const bx::Bore bore
    {
        {origin_.x(), origin_.y(), origin_.z()},
        {axis_.x(), axis_.y(), axis_.z()},
        {e1_.x(), e1_.y(), e1_.z()},
        {e2_.x(), e2_.y(), e2_.z()},
        sMin_, sMax_
    };
    const scalar depth =
        3*returnReduce(d.size() ? max(d) : 0, maxOp<scalar>());

    std::vector<label> who;
    std::vector<double> r;
    std::vector<std::array<double, 3>> c;
    scalar dMin = GREAT;
    for (label i = 0; i < nCandidates; ++i)
    {
        const vector dx(x[i] - origin_);
        const scalar s = dx & axis_;
        const scalar rho = mag(dx - s*axis_), R = 0.5*d[i];
        if
        (
            rho > boreRadius_ && rho - R < boreRadius_ + depth
         && s > sMin_ - R && s < sMax_ + R
        )
        {
            who.push_back(i);
            r.push_back(R);
            c.push_back({x[i].x(), x[i].y(), x[i].z()});
            dMin = min(dMin, d[i]);
        }
    }
    if (decomposed)
    {
        // Every processor's candidates in processor order; who: this
        // processor's copy of each (own or ghost), -1 if it has none
        const label me = Pstream::myProcNo();
        List<List<vector>> allX(Pstream::nProcs());
        List<scalarList> allR(Pstream::nProcs());
        List<labelList> allId(Pstream::nProcs());
        allX[me].setSize(label(who.size()));
        allR[me].setSize(label(who.size()));
        allId[me].setSize(label(who.size()));
        forAll(allX[me], k)
        {
            allX[me][k] = x[who[k]];
            allR[me][k] = r[k];
            allId[me][k] = particles.id()[who[k]];
        }
        Pstream::gatherList(allX);
        Pstream::scatterList(allX);
        Pstream::gatherList(allR);
        Pstream::scatterList(allR);
        Pstream::gatherList(allId);
        Pstream::scatterList(allId);

        Map<label> local(2*x.size());
        forAll(particles.id(), i)
        {
            local.insert(particles.id()[i], i);
        }
        who.clear();
        r.clear();
        c.clear();
        dMin = GREAT;
        forAll(allX, proc)
        {
            forAll(allX[proc], k)
            {
                const auto iter = local.cfind(allId[proc][k]);
                who.push_back(iter.found() ? *iter : -1);
                r.push_back(allR[proc][k]);
                const vector& xk = allX[proc][k];
                c.push_back({xk.x(), xk.y(), xk.z()});
                dMin = min(dMin, 2*allR[proc][k]);
            }
        }
    }
    if (who.empty())
    {
        return;
    }

    int nTheta = 0, nAxial = 0;
    bx::rayCounts(bore, boreRadius_, dMin/raysPerDiameter_, nTheta, nAxial);
    std::vector<std::array<double, 3>> A(who.size());
    bx::exposedAreas
    (
        bore, nTheta, nAxial, who.size(),
        reinterpret_cast<const double (*)[3]>(c.data()), r.data(),
        reinterpret_cast<double (*)[3]>(A.data())
    );

    // The rock's pore pressure at the particle: the load pressure
    const scalarField& pc = pLoad_ ? pLoad_->primitiveField() : p.primitiveField();
    for (std::size_t k = 0; k < who.size(); ++k)
    {
        const label i = who[k];
        if (i >= 0 && cell[i] >= 0)
        {
            force[i] += (pBore - pc[cell[i]])*vector(A[k][0], A[k][1], A[k][2]);
        }
    }
}


const Foam::volScalarField& Foam::bpm::boreholeTraction::loadPressure
(
    const volScalarField& p,
    const volScalarField* pumping,
    const couplingParticles& particles
)
{
    if (!pLoad_)
    {
        pLoad_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    p.name() + "Load",
                    p.time().timeName(),
                    p.mesh(),
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    true
                ),
                p
            )
        );
    }
    volScalarField& pLoad = *pLoad_;
    pLoad == p;

    // The bore's cells: open (the pack's permeability, pumping > 1/2; all
    // cells without a permeability model) within a largest diameter of the
    // wall, reached from the patch through such cells. They hold the
    // bore's fluid in front of the wall, so their pore pressure is that of
    // the rock beside them: the highest p of the neighbours outside the set
    // (filled inwards pass by pass). The highest, not a mean: where a crack
    // beside the cell holds the bore's fluid, a mean would put a drop
    // between the crack and the bore and its gradient would throw the
    // crack mouth's particles into the bore
    // In parallel the set and the fill continue across processor faces
    // (the neighbour processor's cells by swapBoundaryCellList, each step
    // on every processor until no processor has more to do), so that a
    // decomposed run fills as the serial one
    const scalarField& d = particles.d();
    const scalar band =
        boreRadius_ + returnReduce(d.size() ? max(d) : 0, maxOp<scalar>());
    const vectorField& C = mesh_.C();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const cellList& cells = mesh_.cells();
    const label nInternal = mesh_.nInternalFaces();

    // The boundary faces on coupled patches
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    boolList coupledFace(mesh_.nBoundaryFaces(), false);
    DynamicList<label> coupledFaces;
    forAll(pbm, pi)
    {
        if (pbm[pi].coupled())
        {
            for (label f = pbm[pi].start(); f < pbm[pi].start() + pbm[pi].size(); ++f)
            {
                coupledFace[f - nInternal] = true;
                coupledFaces.append(f);
            }
        }
    }
    const bool coupled = returnReduce(coupledFaces.size(), sumOp<label>()) > 0;
    const labelUList& faceOwner = mesh_.faceOwner();

    const auto isOpen = [&](const label c)
    {
        const vector dx(C[c] - origin_);
        const scalar rho = mag(dx - (dx & axis_)*axis_);
        return rho < band && (!pumping || (*pumping)[c] > 0.5);
    };

    // 0 not in the set, 1 in the set (unassigned), 2 assigned
    List<char> state(mesh_.nCells(), char(0));
    DynamicList<label> front;
    for (const label c : mesh_.boundary()[patchi_].faceCells())
    {
        if (!state[c] && isOpen(c))
        {
            state[c] = 1;
            front.append(c);
        }
    }
    DynamicList<label> set(front);
    while (true)
    {
        while (front.size())
        {
            DynamicList<label> next;
            for (const label c : front)
            {
                for (const label f : cells[c])
                {
                    if (f >= nInternal)
                    {
                        continue;
                    }
                    const label o = own[f] == c ? nei[f] : own[f];
                    if (!state[o] && isOpen(o))
                    {
                        state[o] = 1;
                        next.append(o);
                        set.append(o);
                    }
                }
            }
            front.transfer(next);
        }
        if (!coupled)
        {
            break;
        }
        // Across the coupled faces: an open cell beside a set cell
        labelList inSet(state.size());
        forAll(state, c)
        {
            inSet[c] = state[c];
        }
        labelList nbrInSet;
        syncTools::swapBoundaryCellList(mesh_, inSet, nbrInSet);
        for (const label f : coupledFaces)
        {
            const label c = faceOwner[f];
            if (nbrInSet[f - nInternal] && !state[c] && isOpen(c))
            {
                state[c] = 1;
                front.append(c);
                set.append(c);
            }
        }
        if (returnReduce(front.size(), sumOp<label>()) == 0)
        {
            break;
        }
    }

    scalarField& pl = pLoad.primitiveFieldRef();
    const scalarField& pc = p.primitiveField();
    for (label pass = 0; pass < 100; ++pass)
    {
        // The neighbour processors' cells: in the set, and their value
        labelList nbrState;
        scalarList nbrValue;
        if (coupled)
        {
            labelList st(state.size());
            scalarField val(state.size());
            forAll(state, c)
            {
                st[c] = state[c];
                val[c] = state[c] == 2 ? pl[c] : pc[c];
            }
            syncTools::swapBoundaryCellList(mesh_, st, nbrState);
            syncTools::swapBoundaryCellList(mesh_, val, nbrValue);
        }

        DynamicList<label> assigned;
        DynamicList<scalar> value;
        for (const label c : set)
        {
            if (state[c] != 1)
            {
                continue;
            }
            scalar highest = -GREAT;
            bool found = false;
            for (const label f : cells[c])
            {
                if (f >= nInternal)
                {
                    const label bf = f - nInternal;
                    if (coupled && coupledFace[bf] && nbrState[bf] != 1)
                    {
                        highest = max(highest, nbrValue[bf]);
                        found = true;
                    }
                    continue;
                }
                const label o = own[f] == c ? nei[f] : own[f];
                if (state[o] != 1)
                {
                    highest = max(highest, state[o] == 2 ? pl[o] : pc[o]);
                    found = true;
                }
            }
            if (found)
            {
                assigned.append(c);
                value.append(highest);
            }
        }
        if (returnReduce(assigned.size(), sumOp<label>()) == 0)
        {
            break;
        }
        forAll(assigned, k)
        {
            pl[assigned[k]] = value[k];
            state[assigned[k]] = 2;
        }
    }

    // The patch: its cells' values
    pLoad.boundaryFieldRef()[patchi_] ==
        pLoad.boundaryField()[patchi_].patchInternalField();

    // The processor patches: the neighbours' filled values (the gradient of
    // the load pressure across them); the other patches keep p's
    if (coupled)
    {
        auto& bf = pLoad.boundaryFieldRef();
        const label nReq = Pstream::nRequests();
        forAll(bf, pi)
        {
            if (bf[pi].coupled())
            {
                bf[pi].initEvaluate(Pstream::defaultCommsType);
            }
        }
        if (Pstream::defaultCommsType == Pstream::commsTypes::nonBlocking)
        {
            Pstream::waitRequests(nReq);
        }
        forAll(bf, pi)
        {
            if (bf[pi].coupled())
            {
                bf[pi].evaluate(Pstream::defaultCommsType);
            }
        }
    }
    return pLoad;
}


// ************************************************************************* //
