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

Class
    Foam::BinnedCollision

Group
    fbald cohesiveContact

Description
    A collision model for the colliding cloud with the candidate search of
    the fast DEM codes, in place of pairCollision's cell-to-cell search. It
    calls the same pair and wall models (pairHertzMindlinJKR,
    wallHertzMindlin and the stock ones) unchanged, so the physics is that
    of pairCollision with the same models.

    - Positions: the Cartesian position of every parcel is computed once a
      collision sub-step into a contiguous array (pairCollision computes it
      for each candidate pair from the barycentric coordinates). A pair or
      wall model with the Cartesian fast path (CartesianPairModel,
      CartesianWallModel: pairHertzMindlinJKR, wallHertzMindlin) takes
      these positions directly (the same values, so the same arithmetic);
      other models are called through PairModel and WallModel and
      recompute them.
    - Bins: a uniform grid over the parcels' bounds with bins no smaller
      than maxInteractionDistance + skin, so the 27 bins around a parcel's
      bin hold every parcel within that range (a bed fills a small part of
      its column; wall faces outside the bins have no candidates).
    - Verlet lists: a half neighbour list (pairs i < j within
      maxInteractionDistance + skin) and a list of the wall faces within
      maxInteractionDistance/2 + skin + the face's envelope of each
      parcel, both in compressed rows (contiguous arrays). The envelope of
      a face is how far its points may move without renewing the lists:
      2A on a vibrating patch (its analytic motion), twice the bound of the
      mesh motion at its points where the motion solver gives that bound
      (the wallDisplacementBound interface, as ultrasonicWallMotion does;
      with another motion solver, 2A on every face sharing a point with a
      vibrating patch). The pair list is rebuilt only when a parcel has
      moved more than skin/2 since its build, the wall list when a
      parcel's displacement plus the largest wall-point displacement
      beyond its face's envelope exceeds skin/2, both when parcels were
      added or removed.
      Between rebuilds a listed pair is passed to the pair model when its
      centres are within maxInteractionDistance.
    - Walls: faces of wall patches (area fraction above 0.5, as
      pairCollision) and of the patches named in particleWalls, whatever
      their type: a gas inlet listed there is a distributor, open to the
      gas and solid to the particles (the stock pairCollision does not
      read this entry). Nearest points sorted into flat and sharp sites
      with pairCollision's rules, wall data from the boundary value of the
      field named by entry U (the project's Uwall: zero on a distributor;
      the gas velocity there would be a moving wall), read each sub-step. On a
      moving mesh, a patch whose pointDisplacement condition has a known
      law (the analyticWallMotion interface, as ultrasonicWallDisplacement
      does) is placed where that law puts it at the sub-step time (its
      faces shifted by the offset from the position the mesh last moved
      them to) and moves at the law's velocity of that time;
      analyticWallMotion no turns this off (mesh faces and U as
      pairCollision). The envelope covers that offset.
    - Contact history lives in the parcels' collision records (tangential
      springs, JKR contact state), so it survives rebuilds, restarts and
      processor transfers; records not touched in a sub-step expire as
      with pairCollision. In Cartesian sub-cycles with a fast-path pair
      model the history of the listed real-real pairs is taken out of the
      records into arrays in neighbour-list order once a fluid step (and
      after a list build), used and expired there sub-step by sub-step by
      the same rules, and written back at the end of the fluid step
      (before a list build): no record search inside the sub-cycles. When
      the next fluid step has the same parcels in the same order and no
      list build came between, the arrays are kept as they were written
      back (the records they wrote expire untouched after the first
      sub-step), so only a build or a change of parcels reads the records.
      The parcels' arrays are kept in bin order (sorted at each pair-list
      build), so that the neighbours of a parcel lie near it in memory. The
      pair model then takes the whole list in one call
      (CartesianPairModel::evaluatePairs) over the parcels' velocities,
      spins, radii, masses and inertias, gathered into arrays in the
      sub-step's pass over the parcels (CartesianParcels); its forces are
      summed there and given to the parcels once. The JKR contact radius
      of a pair in contact is iterated from its value of the last
      sub-step (one Halley step at rest). The same contacts
      and, up to round-off, the same trajectories as with the history in
      the records (flatHistory no).
    - Sub-cycling: as pairCollision, the largest count the pair and wall
      models ask for; a fast-path pair model is asked for the impact of
      the fastest parcel that can touch another within the fluid step
      (contactSpeed), not of the fastest parcel of the cloud.

    - Parallel: at each build every processor's mesh bounds are gathered
      and each parcel within maxInteractionDistance + skin of another
      processor's bounds is listed for it; each sub-step those parcels are
      sent as halo copies (at a build the parcel with its collision
      records, as pairCollision refers them; between builds, for a
      fast-path pair model, only their position, velocity and angular
      momentum) and every processor evaluates its real
      parcels against the halo copies. Both sides of a pair across the
      boundary thus compute the same force (the pair models are exactly
      antisymmetric) and keep their own records. The rebuild decision is
      reduced over the processors. Wall faces are not referred across
      processors: a particle meets the wall faces of its own processor,
      which covers walls cut by a processor boundary where they are flat
      (the nearest point of a flat wall lies under the particle's own
      cell); a sharp wall edge or corner across a processor boundary is
      not seen. Cyclic (periodic) patches are not supported and stop the
      run with a FatalError.

Usage
    In constant/kinematicCloudProperties:
    \verbatim
    subModels
    {
        collisionModel  binnedCollision;

        binnedCollisionCoeffs
        {
            maxInteractionDistance  4.2e-5; // >= largest diameter + the
                                            // JKR interaction gap
                                            // (checked)
            skin        4e-6;   // optional, >= 0; default 0.1 x
                                // maxInteractionDistance
            binSize     4.6e-5; // optional, >= maxInteractionDistance + skin
                                // (the default)
            U           Uwall;  // optional, field of the wall data
            analyticWallMotion yes; // optional (default yes): vibrating
                                // walls at the sub-step time
            particleWalls (inlet);  // optional (default ()): patches that
                                // are walls for the particles only
            flatHistory yes;    // optional (default yes): pair history
                                // in arrays during Cartesian sub-cycles

            pairModel   pairHertzMindlinJKR;
            pairHertzMindlinJKRCoeffs { ... }

            wallModel   wallHertzMindlin;
            wallHertzMindlinCoeffs { ... }
        }
    }
    \endverbatim

SourceFiles
    BinnedCollision.C        (the sub-step)
    BinnedCollisionBuild.C   (the bins and the lists' renewal)
    BinnedCollisionPairs.C   (the pair evaluation)
    and the engine's parts, each its own class:
    binGrid.H                (the bins)
    binnedPairList           (the half neighbour list)
    binnedWallCandidates     (wall faces, their motion and envelopes, the
                              parcels' candidate faces)
    BinnedWallContacts       (the wall interaction)
    BinnedHalo               (the halo exchange between processors)
    FlatPairHistory          (the pair history in arrays)
    BinnedContactSpeed       (the contact-speed bound)

\*---------------------------------------------------------------------------*/

#ifndef BinnedCollision_H
#define BinnedCollision_H

#include "CollisionModel.H"
#include "binGrid.H"
#include "binnedPairList.H"
#include "binnedWallCandidates.H"
#include "BinnedWallContacts.H"
#include "BinnedHalo.H"
#include "FlatPairHistory.H"
#include "CartesianPairModel.H"
#include "CartesianWallModel.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class PairModel;

/*---------------------------------------------------------------------------*\
                      Class BinnedCollision Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class BinnedCollision
:
    public CollisionModel<CloudType>
{
    // Private typedefs

        typedef typename CloudType::parcelType parcelType;


    // Private data

        //- Pair and wall contact models
        autoPtr<PairModel<CloudType>> pairModel_;
        autoPtr<WallModel<CloudType>> wallModel_;

        //- Their fast paths (Cartesian positions, history in arrays), or
        //  nullptr for a model without
        const CartesianPairModel<CloudType>* fastPair_;
        const CartesianWallModel<CloudType>* fastWall_;

        //- Largest centre distance of an interacting pair
        scalar maxInteractionDistance_;

        //- Verlet skin
        scalar skin_;

        //- Smallest bin edge
        scalar binSize_;

        //- Name of the field whose wall values are the wall data
        word UName_;

        //- Cartesian sub-cycles: the contact history of the listed pairs
        //  in arrays for the whole fluid step (entry flatHistory, default
        //  yes), in the collision records otherwise
        bool flatHistoryEnabled_;

        //- The parcels, their origIds and positions this sub-step, in the
        //  engine's order (bin by bin since the last pair-list build, so
        //  that a parcel's neighbours lie near it in the arrays)
        DynamicList<parcelType*> parcels_;
        DynamicList<label> origIds_;
        DynamicList<point> positions_;

        //- The engine's index of each parcel, in cloud order
        DynamicList<label> engineIndex_;

        //- While the history is in arrays: the parcels' velocities,
        //  angular velocities, radii, masses and moments of inertia of
        //  this sub-step, and the pair forces and torques summed
        DynamicList<vector> parcelU_;
        DynamicList<vector> parcelOmega_;
        DynamicList<scalar> parcelR_;
        DynamicList<scalar> parcelMass_;
        DynamicList<scalar> parcelI_;
        DynamicList<vector> parcelF_;
        DynamicList<vector> parcelTorque_;

        //- The half neighbour list
        binnedPairList pairList_;

        //- Wall faces and each parcel's candidates, and their interaction
        binnedWallCandidates walls_;
        BinnedWallContacts<CloudType> wallContacts_;

        //- Parallel: the halo copies from other processors
        BinnedHalo<parcelType> halo_;

        //- The pair history in arrays during Cartesian sub-cycles
        FlatPairHistory<parcelType> history_;

        //- Parcel ordering of the last build still valid
        bool valid_;

        //- Number of sub-steps and of list builds
        label nSteps_;
        label nBuilds_;

        //- Positions given by the cloud (Cartesian sub-cycles), in cloud
        //  order, or nullptr: from the barycentric coordinates
        const UList<point>* externalPositions_;


    // Private Member Functions

        //- The patches that are walls for the particles whatever their
        //  type (entry particleWalls), per patch
        static boolList readParticleWalls
        (
            const dictionary& coeffs,
            const polyBoundaryMesh& patches
        );

        //- Check the particle sizes against the interaction distance
        void checkSizes() const;

        //- Gather parcel pointers and positions; false if the set changed
        bool gatherParcels();

        //- Whether the pair lists (a parcel moved more than skin/2) and
        //  the wall lists (parcel plus wall-point motion above skin/2) are
        //  out of date
        void staleLists(bool& pairs, bool& walls) const;

        //- Build the bins and the pair and/or the wall lists
        void buildLists(const bool pairs, const bool walls);

        //- Put the parcels' arrays in bin order (binParcels: the old
        //  index of each new one; the identity afterwards)
        void sortIntoBinOrder(labelList& binParcels);

        //- Whether this sub-step keeps the pair history in the arrays
        bool useFlatHistory() const;

        //- Take the pair history into the arrays, write it back
        void takeHistory();
        void returnHistory();

        //- Evaluate the listed pairs (real-real, then real-halo)
        void pairInteraction();


public:

    //- Runtime type information
    TypeName("binnedCollision");


    // Constructors

        //- Construct from dictionary
        BinnedCollision(const dictionary& dict, CloudType& owner);

        //- Construct copy (not implemented: the sub-models are not cloned)
        BinnedCollision(const BinnedCollision<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            return autoPtr<CollisionModel<CloudType>>
            (
                new BinnedCollision<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~BinnedCollision();


    // Member Functions

        //- Number of list builds so far
        label nBuilds() const
        {
            return nBuilds_;
        }

        //- Number of collision sub-cycles (the pair and wall models ask)
        virtual label nSubCycles() const;

        //- Evaluate the collisions of one sub-step
        virtual void collide();

        //- Whether the pair and wall models have the Cartesian fast path
        //  (CartesianPairModel, CartesianWallModel: pairHertzMindlinJKR,
        //  wallHertzMindlin): then the cloud may give the positions itself
        //  (CartesianCollidingCloud)
        bool cartesianModels() const;

        //- Take the parcels' positions from the cloud (in cloud order)
        //  until called with nullptr, which ends the sub-cycles of a fluid
        //  step (the pair history goes back into the collision records)
        void setPositions(const UList<point>* positions);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BinnedCollision.C"
    #include "BinnedCollisionBuild.C"
    #include "BinnedCollisionPairs.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
