/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
License
    This file is part of fbald.

    fbald is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    fbald is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with fbald.  If not, see <http://www.gnu.org/licenses/>.
\*---------------------------------------------------------------------------*/

#include "BinnedCollision.H"
#include "BinnedContactSpeed.H"
#include "profiling.H"
#include "PairModel.H"
#include "WallModel.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "contactCoeffs.H"
#include "collisionRecordsInPlace.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::boolList Foam::BinnedCollision<CloudType>::readParticleWalls
(
    const dictionary& coeffs,
    const polyBoundaryMesh& patches
)
{
    // Every name must be a patch of the mesh (not a processor patch)
    boolList particleWall(patches.size(), false);
    const wordList names
    (
        coeffs.template lookupOrDefault<wordList>("particleWalls", wordList())
    );
    for (const word& name : names)
    {
        const label patchi = patches.findPatchID(name);
        if (patchi < 0 || isA<processorPolyPatch>(patches[patchi]))
        {
            DynamicList<word> allowed;
            for (const polyPatch& patch : patches)
            {
                if (!isA<processorPolyPatch>(patch))
                {
                    allowed.append(patch.name());
                }
            }
            FatalIOErrorInFunction(coeffs)
                << "Entry 'particleWalls' names " << name
                << ", not a patch of the mesh; allowed patch names: "
                << allowed << " in " << coeffs.name() << exit(FatalIOError);
        }
        particleWall[patchi] = true;
    }
    return particleWall;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::checkSizes() const
{
    scalar dMax = 0;
    for (const parcelType* pPtr : parcels_)
    {
        dMax = max(dMax, pPtr->d());
    }

    // A JKR pair interacts up to its release gap beyond touching (edem:
    // attraction from delta_c on approach)
    const CartesianPairModel<CloudType>* fastPtr = fastPair_;
    const scalar gap = fastPtr ? fastPtr->separationDistance() : 0;

    if (dMax + gap > maxInteractionDistance_)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry 'maxInteractionDistance' = " << maxInteractionDistance_
            << " is below the largest particle diameter " << dMax
            << " plus the JKR interaction gap " << gap
            << " in " << this->coeffDict().name() << exit(FatalIOError);
    }
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::gatherParcels()
{
    const label n = this->owner().size();
    bool same = (parcels_.size() == n);

    // With the fast-path pair loop, what it reads, in the same pass; within
    // the Cartesian sub-cycles of a fluid step (history in the arrays) the
    // radii, masses and moments of inertia stay those of its first
    // sub-step: sizes and densities do not change there
    const bool flat = useFlatHistory();
    bool sizesKept = flat && history_.taken() && same;
    if (flat && !sizesKept)
    {
        parcelU_.setSize(n);
        parcelOmega_.setSize(n);
        parcelR_.setSize(n);
        parcelMass_.setSize(n);
        parcelI_.setSize(n);
    }

    auto take = [&](parcelType& p, const label i, const label k)
    {
        positions_[i] =
            externalPositions_ ? (*externalPositions_)[k] : p.position();
        p.f() = Zero;
        p.torque() = Zero;
        if (sizesKept)
        {
            // p.omega() is angularMomentum/momentOfInertia()
            parcelU_[i] = p.U();
            parcelOmega_[i] = p.angularMomentum()/parcelI_[i];
        }
        else if (flat)
        {
            parcelU_[i] = p.U();
            parcelOmega_[i] = p.omega();
            parcelR_[i] = 0.5*p.d();
            parcelMass_[i] = p.mass();
            parcelI_[i] = p.momentOfInertia();
        }
    };

    // Cloud order k, the engine's order engineIndex_[k]
    label k = 0;
    if (same)
    {
        for (parcelType& p : this->owner())
        {
            const label i = engineIndex_[k];
            if (parcels_[i] != &p || origIds_[i] != p.origId())
            {
                same = false;
                break;
            }
            take(p, i, k);
            ++k;
        }
    }

    if (!same)
    {
        // Everything from the parcels again (the arrays already have n
        // entries: sizesKept needed as many parcels as before)
        sizesKept = false;
        history_.invalidate();
        parcels_.setSize(n);
        origIds_.setSize(n);
        positions_.setSize(n);
        engineIndex_.setSize(n);

        k = 0;
        for (parcelType& p : this->owner())
        {
            engineIndex_[k] = k;
            parcels_[k] = &p;
            origIds_[k] = p.origId();
            take(p, k, k);
            ++k;
        }
    }

    return same;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::staleLists
(
    bool& pairs,
    bool& walls
) const
{
    pairs = sqrt(pairList_.maxDisplacementSqr(positions_)) > 0.5*skin_;
    walls = walls_.staleness(this->owner().mesh(), positions_) > 0.5*skin_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::BinnedCollision<CloudType>::BinnedCollision
(
    const dictionary& dict,
    CloudType& owner
)
:
    CollisionModel<CloudType>(dict, owner, typeName),
    pairModel_(nullptr),
    wallModel_(nullptr),
    fastPair_(nullptr),
    fastWall_(nullptr),
    maxInteractionDistance_(0),
    skin_(0),
    binSize_(0),
    UName_(this->coeffDict().template lookupOrDefault<word>("U", word("U"))),
    flatHistoryEnabled_
    (
        this->coeffDict().template lookupOrDefault<bool>("flatHistory", true)
    ),
    walls_
    (
        this->coeffDict().template lookupOrDefault<bool>
        (
            "analyticWallMotion",
            true
        ),
        readParticleWalls(this->coeffDict(), owner.mesh().boundaryMesh())
    ),
    valid_(false),
    nSteps_(0),
    nBuilds_(0),
    externalPositions_(nullptr)
{
    using namespace contactCoeffs;
    const dictionary& coeffs = this->coeffDict();

    for (const polyPatch& patch : owner.mesh().boundaryMesh())
    {
        if (isA<cyclicPolyPatch>(patch))
        {
            FatalErrorInFunction
                << typeName << " does not support cyclic (periodic) patches"
                << " such as " << patch.name() << ": use pairCollision"
                << exit(FatalError);
        }
    }

    maxInteractionDistance_ =
        readBounded(coeffs, "maxInteractionDistance", 0, false, VGREAT, true);
    skin_ =
        readBoundedOrDefault
        (
            coeffs, "skin", 0.1*maxInteractionDistance_, 0, true, VGREAT, true
        );

    const scalar minBin = maxInteractionDistance_ + skin_;
    binSize_ = minBin;
    if (coeffs.found("binSize"))
    {
        binSize_ = coeffs.get<scalar>("binSize");
        if (binSize_ < minBin)
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'binSize' = " << binSize_ << " is below "
                << "maxInteractionDistance + skin = " << minBin
                << " (itself at least the particle diameter): the bins "
                << "around a parcel would miss neighbours, in "
                << coeffs.name() << exit(FatalIOError);
        }
    }

    const wordList particleWalls
    (
        coeffs.template lookupOrDefault<wordList>("particleWalls", wordList())
    );

    pairModel_.reset(PairModel<CloudType>::New(coeffs, this->owner()).ptr());
    wallModel_.reset(WallModel<CloudType>::New(coeffs, this->owner()).ptr());
    fastPair_ =
        dynamic_cast<const CartesianPairModel<CloudType>*>(&pairModel_());
    fastWall_ =
        dynamic_cast<const CartesianWallModel<CloudType>*>(&wallModel_());

    Info<< "    " << typeName << ": maxInteractionDistance = "
        << maxInteractionDistance_ << " m, skin = " << skin_
        << " m, bin size >= " << binSize_ << " m, wall data from field "
        << UName_ << ", particle walls beyond the wall patches "
        << particleWalls << ", pair history in "
        << (
               flatHistoryEnabled_
             ? "arrays during Cartesian sub-cycles"
             : "the records"
           )
        << nl;
}


template<class CloudType>
Foam::BinnedCollision<CloudType>::BinnedCollision
(
    const BinnedCollision<CloudType>& cm
)
:
    CollisionModel<CloudType>(cm),
    pairModel_(nullptr),
    wallModel_(nullptr),
    fastPair_(nullptr),
    fastWall_(nullptr),
    maxInteractionDistance_(cm.maxInteractionDistance_),
    skin_(cm.skin_),
    binSize_(cm.binSize_),
    UName_(cm.UName_),
    flatHistoryEnabled_(cm.flatHistoryEnabled_),
    walls_(cm.walls_),
    valid_(false),
    nSteps_(0),
    nBuilds_(0),
    externalPositions_(nullptr)
{
    // The pair and wall models cannot be cloned
    NotImplemented;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::BinnedCollision<CloudType>::~BinnedCollision()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::BinnedCollision<CloudType>::nSubCycles() const
{
    label nSubCycles = 1;

    if (pairModel_->controlsTimestep())
    {
        const CartesianPairModel<CloudType>* fastPairPtr = fastPair_;

        // A fast-path model resolves the fastest particle that can touch
        // another in this step; other models, the fastest particle
        label nPair = 1;
        if (fastPairPtr)
        {
            const scalar separation =
                returnReduce(fastPairPtr->separationDistance(), maxOp<scalar>());
            nPair =
                fastPairPtr->nSubCycles
                (
                    BinnedContactSpeed<CloudType>::fastestToTouch
                    (
                        this->owner(), separation
                    )
                );
        }
        else
        {
            nPair = pairModel_->nSubCycles();
        }

        nSubCycles =
            max(nSubCycles, returnReduce(nPair, maxOp<label>()));
    }

    if (wallModel_->controlsTimestep())
    {
        nSubCycles =
            max
            (
                nSubCycles,
                returnReduce(wallModel_->nSubCycles(), maxOp<label>())
            );
    }

    return nSubCycles;
}


template<class CloudType>
bool Foam::BinnedCollision<CloudType>::cartesianModels() const
{
    return
        fastPair_ && fastWall_;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::setPositions
(
    const UList<point>* positions
)
{
    if (!positions && history_.taken())
    {
        returnHistory();
    }
    externalPositions_ = positions;
}


template<class CloudType>
void Foam::BinnedCollision<CloudType>::collide()
{
    addProfiling(gather, "binnedCollision::gatherParcels");
    const bool sameParcels = gatherParcels();
    endProfiling(gather);

    if (history_.taken() && !sameParcels)
    {
        // The arrays refer to the parcels of the fluid step's start
        FatalErrorInFunction
            << "the parcels changed within the Cartesian sub-cycles of a"
            << " fluid step" << abort(FatalError);
    }

    walls_.updateMotion(this->owner().mesh());

    bool rebuild = true;
    bool rebuildWalls = true;
    if (valid_ && sameParcels)
    {
        staleLists(rebuild, rebuildWalls);
    }
    if (Pstream::parRun())
    {
        // Pair lists together (the halo copies follow them); wall lists
        // are local
        addProfiling(agree, "binnedCollision::rebuildReduce");
        reduce(rebuild, orOp<bool>());
    }
    rebuildWalls = rebuildWalls || rebuild;

    if (rebuildWalls)
    {
        if (rebuild && history_.taken())
        {
            // The arrays follow the pair list's order
            addProfiling(ret, "binnedCollision::returnHistory");
            returnHistory();
        }
        addProfiling(lists, "binnedCollision::lists");
        buildLists(rebuild, rebuildWalls);
    }

    if (Pstream::parRun())
    {
        addProfiling(halo, "binnedCollision::halo");
        // A model without the fast path reads the copies' own positions,
        // which only the whole exchange sets
        const scalar listRange = maxInteractionDistance_ + skin_;
        if (rebuild || !fastPair_)
        {
            halo_.exchange(this->owner().mesh(), parcels_, positions_);
            halo_.buildPairs(positions_, listRange);
            if (debug)
            {
                Pout<< "    " << typeName << ": " << halo_.copies().size()
                    << " halo copies, " << halo_.neighbours().size()
                    << " listed real-halo pairs" << endl;
            }
        }
        else
        {
            halo_.update(parcels_, positions_);
        }
    }

    if (!history_.taken() && useFlatHistory())
    {
        addProfiling(take, "binnedCollision::takeHistory");
        takeHistory();
    }

    {
        addProfiling(pairs, "binnedCollision::pairs");
        pairInteraction();
    }
    {
        addProfiling(walls, "binnedCollision::walls");
        wallContacts_.evaluate
        (
            this->owner().mesh(), walls_, parcels_, positions_, wallModel_(),
            fastWall_, UName_
        );
    }

    // Contacts not touched this sub-step expire, as in pairCollision
    addProfiling(records, "binnedCollision::records");
    if (history_.taken())
    {
        history_.expire();
    }
    for (parcelType& p : this->owner())
    {
        collisionRecordList& records = p.collisionRecords();
        if (records.pairRecords().size() || records.wallRecords().size())
        {
            collisionRecordsInPlace::expire(records);
        }
    }

    ++nSteps_;
}


// ************************************************************************* //
