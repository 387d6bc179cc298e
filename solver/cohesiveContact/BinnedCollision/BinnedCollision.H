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
    BinnedCollision.C             (the sub-step, its lists' renewal)
    BinnedCollisionPairLists.C    (bins, pair list)
    BinnedCollisionWalls.C        (wall faces, envelopes, candidates, sites)
    BinnedCollisionHalo.C         (halo exchange between processors)
    BinnedCollisionPairs.C        (pair evaluation, history in arrays)
    BinnedCollisionContactSpeed.C (the contact-speed bound)
    binGrid.H, wallSites.H        (the bins; the wall-site geometry)

\*---------------------------------------------------------------------------*/

#ifndef BinnedCollision_H
#define BinnedCollision_H

#include "CollisionModel.H"
#include "binGrid.H"
#include "CartesianPairModel.H"
#include "CartesianWallModel.H"
#include "WallSiteData.H"
#include "DynamicList.H"
#include "boundBox.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class PairModel;

template<class CloudType>
class WallModel;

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

        //- Vibrating walls at their analytic position and velocity at the
        //  sub-step time (patches of a moving mesh whose pointDisplacement
        //  condition is an analyticWallMotion)
        bool analyticWallMotion_;

        //- Per patch: a wall for the particles though not a wall patch
        //  (entry particleWalls)
        boolList particleWall_;

        //- Per patch: vibrating, offset of the wall from its mesh faces
        //  and wall velocity at this sub-step, and the envelope (2A) of its
        //  analytic motion
        boolList patchVibrating_;
        List<vector> patchOffset_;
        List<vector> patchVelocity_;
        scalarList patchEnvelope_;

        //- The parcels, their origIds and positions this sub-step, in the
        //  engine's order (bin by bin since the last pair-list build, so
        //  that a parcel's neighbours lie near it in the arrays)
        DynamicList<parcelType*> parcels_;
        DynamicList<label> origIds_;
        DynamicList<point> positions_;

        //- The engine's index of each parcel, in cloud order
        DynamicList<label> engineIndex_;

        //- Positions at the last build of the pair and of the wall lists
        DynamicList<point> buildPositions_;
        DynamicList<point> wallBuildPositions_;

        //- Half neighbour list in compressed rows
        DynamicList<label> pairStart_;
        DynamicList<label> pairNeighbours_;

        //- Candidate wall faces of each parcel in compressed rows
        DynamicList<label> wallStart_;
        DynamicList<label> wallNeighbours_;

        //- Wall faces (mesh face labels), the envelope of each (the
        //  analytic wall motion the lists cover) and their points where
        //  the DEM saw them at the last build, face by face
        DynamicList<label> wallFaces_;
        scalarList wallFaceEnvelope_;
        DynamicList<point> buildWallPoints_;

        //- Parallel: mesh bounds of every processor at the last build
        List<boundBox> procBounds_;

        //- Parallel: the parcels each processor receives as halo copies
        //  (those within maxInteractionDistance + skin of its bounds at
        //  the last build)
        List<DynamicList<label>> sendLists_;

        //- Parallel: the halo copies of this sub-step and their positions
        PtrList<parcelType> halo_;
        DynamicList<point> haloPositions_;

        //- Parallel: pairs of real parcels and halo copies, compressed rows
        DynamicList<label> haloStart_;
        DynamicList<label> haloNeighbours_;

        //- Cartesian sub-cycles: the contact history of the listed pairs
        //  in the engine's arrays for the whole fluid step (entry
        //  flatHistory, default yes), in the collision records otherwise
        bool flatHistoryEnabled_;

        //- The history of the listed real-real pairs in neighbour-list
        //  order while taken from the records: the tangential spring as
        //  the lower parcel's record holds it, the state (bit 1 in
        //  contact, bit 2 touched this sub-step) and the root sqrt(a) of
        //  the JKR contact radius of the last sub-step, the start of the
        //  next one's iteration
        DynamicList<vector> pairSpring_;
        DynamicList<unsigned char> pairState_;
        DynamicList<scalar> pairRoot_;
        bool historyTaken_;

        //- The arrays still hold what the records got at the last return
        //  (the same parcels in the same order, no list build since):
        //  the next take keeps them, and the returned records, not
        //  touched in the sub-steps, expire after the first
        bool arraysMatchRecords_;

        //- While the history is taken: the parcels' velocities, angular
        //  velocities, radii, masses and moments of inertia of this
        //  sub-step, and the pair forces and torques summed
        DynamicList<vector> parcelU_;
        DynamicList<vector> parcelOmega_;
        DynamicList<scalar> parcelR_;
        DynamicList<scalar> parcelMass_;
        DynamicList<scalar> parcelI_;
        DynamicList<vector> parcelF_;
        DynamicList<vector> parcelTorque_;

        //- Parcel index by origId of the parcels of this processor's
        //  origin (-1: none), while taking the history
        DynamicList<label> localById_;

        //- Parcel ordering of the last build still valid
        bool valid_;

        //- Number of sub-steps and of list builds
        label nSteps_;
        label nBuilds_;

        //- Positions given by the cloud (Cartesian sub-cycles), in cloud
        //  order, or nullptr: from the barycentric coordinates
        const UList<point>* externalPositions_;


    // Private Member Functions

        //- Check the particle sizes against the interaction distance
        void checkSizes() const;

        //- Offsets and velocities of the vibrating walls at this time
        void updateWallMotion();

        //- Gather parcel pointers and positions; false if the set changed
        bool gatherParcels();

        //- Whether the pair lists (a parcel moved more than skin/2) and
        //  the wall lists (parcel plus wall-point motion above skin/2) are
        //  out of date
        void staleLists(bool& pairs, bool& walls) const;

        //- Largest contact speed (|U| + |omega| r) of the parcels that can
        //  touch another parcel within this fluid step, for pairs that
        //  touch up to the given gap beyond the sum of their radii;
        //  parallel: with the parcels of other processors (one exchange)
        scalar contactSpeed(const scalar separation) const;

        //- Build the bins and the pair and/or the wall lists
        void buildLists(const bool pairs, const bool walls);

        //- Put the parcels' arrays in bin order (binParcels: the old
        //  index of each new one; the identity afterwards)
        void sortIntoBinOrder(labelList& binParcels);

        //- Build the wall faces, their envelopes and each parcel's
        //  candidate faces from the bins of a build
        void buildWallLists
        (
            const binnedCollisionDetail::binGrid& grid,
            const labelList& binStart,
            const labelList& binParcels,
            const boundBox& parcelBb
        );

        //- Parallel: choose the parcels to send at a build
        void buildSendLists();

        //- Parallel: send the halo copies whole, at a build
        void exchangeHalo();

        //- Parallel: between builds, only the copies' state (position,
        //  velocity, angular momentum): a fast-path pair model reads
        //  nothing else that changes, nor the copies' records
        void updateHalo();

        //- Parallel: list the real-halo pairs at a build
        void buildHaloLists();

        //- Whether this sub-step keeps the pair history in the arrays
        bool useFlatHistory() const;

        //- Move the history of the listed real-real pairs from the
        //  parcels' collision records into the arrays (the records keep
        //  the pairs with halo copies and the wall contacts)
        void takeHistory();

        //- The reading of takeHistory when the arrays are out of date
        void takeHistoryFromRecords();

        //- Write the arrays' history back into the collision records
        //  (both parcels of a pair, unaccessed as after a sub-step)
        void returnHistory();

        //- Evaluate the listed pairs (real-real, then real-halo)
        void pairInteraction();

        //- Evaluate the wall sites of every parcel with candidate faces
        void wallInteraction();

        //- Whether a point lies within the given squared range of one of a
        //  list of points (a single range, or one per point)
        static bool nearDuplicate
        (
            const UList<point>& points,
            const point& pt,
            const scalar rangeSqr
        );

        static bool nearDuplicate
        (
            const UList<point>& points,
            const point& pt,
            const UList<scalar>& rangeSqr
        );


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
    #include "BinnedCollisionPairLists.C"
    #include "BinnedCollisionWalls.C"
    #include "BinnedCollisionHalo.C"
    #include "BinnedCollisionPairs.C"
    #include "BinnedCollisionContactSpeed.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
