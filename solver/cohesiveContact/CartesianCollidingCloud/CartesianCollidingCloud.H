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
    Foam::CartesianCollidingCloud

Description
    A colliding cloud whose DEM sub-cycles move the parcels in Cartesian
    coordinates and track them through the mesh once per fluid step.

    Upstream's CollidingCloud tracks every parcel through the mesh in every
    collision sub-cycle (three passes over the cloud, barycentric tracking,
    the fluid forces re-interpolated); with binnedCollision that is about
    half of a DEM step's cost. Here, for each fluid step of n sub-cycles:

      - the gas values at each parcel (Uc, rhoc, muc) are interpolated once;
      - each sub-cycle: half kick with the stored contact force, drift
        x += U dt_s, the fluid forces over dt_s (implicit drag included,
        with the cached gas values, sources into the start cell),
        binnedCollision on the Cartesian positions, half kick;
      - the parcel is then tracked once from its start to its end position
        (patch interactions, escapes and processor transfers as upstream),
        with the forces switched off and the displacement over the step as
        its velocity, in one segment per cell crossed (with nothing to
        integrate, the cloud's maxCo, which splits upstream's tracks into
        force steps, is lifted for it); its true velocity waits in UTurb,
        which nothing reads without a dispersion model.

    The gas is interpolated at the start-of-step position: a parcel moves a
    small part of a cell per fluid step. It needs the
    contact models that take Cartesian positions (pairHertzMindlinJKR,
    wallHertzMindlin) inside binnedCollision, and no dispersion model;
    otherwise, or with one sub-cycle, the cloud moves as upstream.

    The fluid forces' coefficients (the force models' explicit part Su and
    implicit drag coefficient Sp, the effective mass) are evaluated at the
    first sub-cycle and held over the fluid step, as a coupled CFD-DEM code
    holds the fluid force between couplings; the drag still acts on each
    sub-cycle's velocity (implicitly, through Sp). Only their dependence on
    the parcel's own velocity (the drag's Reynolds number) is frozen, over
    a fluid step that is a small part of the particle relaxation time. With
    fluidForces subCycle every sub-cycle calls the parcel's own calc.

    Selected by the cloud's solution entries (kinematicCloudProperties):

        solution
        {
            cartesianSubCycles yes;     // default no
            fluidForces fluidStep;      // or subCycle; default fluidStep
        }

SourceFiles
    CartesianCollidingCloud.C

\*---------------------------------------------------------------------------*/

#ifndef CartesianCollidingCloud_H
#define CartesianCollidingCloud_H

#include "DynamicList.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType> class BinnedCollision;

/*---------------------------------------------------------------------------*\
                   Class CartesianCollidingCloud Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CartesianCollidingCloud
:
    public CloudType
{
public:

    typedef typename CloudType::parcelType parcelType;

    typedef BinnedCollision<typename CloudType::collidingCloudType>
        binnedType;


private:

    // Private data

        //- Cartesian sub-cycles requested (solution dictionary)
        bool cartesianSubCycles_;

        //- Parcels of this fluid step, in cloud order
        DynamicList<parcelType*> parcels_;

        //- Start-of-step and current positions
        DynamicList<point> x0_;
        DynamicList<point> x_;

        //- Gas values at the start-of-step positions
        DynamicList<vector> Uc_;
        DynamicList<scalar> rhoc_;
        DynamicList<scalar> muc_;

        //- Fluid force coefficients held over the fluid step (otherwise
        //  the parcel's calc at every sub-cycle)
        bool holdFluidForces_;

        //- Per parcel: Alpha and Beta of the velocity integration
        //  (dU = (Alpha - Beta U) dtEff), the non-coupled part of Alpha,
        //  the effective mass, dtEff, dt Sp and the parcel count
        DynamicList<vector> forceAlpha_;
        DynamicList<scalar> forceBeta_;
        DynamicList<vector> forceAlphaNonCoupled_;
        DynamicList<scalar> massEff_;
        DynamicList<scalar> dtEff_;
        DynamicList<scalar> Spu_;
        DynamicList<scalar> nParticle_;


    // Private Member Functions

        //- The collision model when it can take Cartesian positions,
        //  otherwise nullptr
        binnedType* binnedEngine();

        //- Evaluate parcel i's fluid force coefficients for sub-cycles
        //  of dt (its gas values in td)
        template<class TrackCloudType>
        void holdFluidForces
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td,
            const label i,
            const scalar dt
        );

        //- Integrate parcel i's velocity over dt with its held fluid
        //  forces, the momentum sources into its cell
        template<class TrackCloudType>
        void applyFluidForces
        (
            TrackCloudType& cloud,
            const label i,
            const scalar dt
        );

        //- No copy construct
        CartesianCollidingCloud(const CartesianCollidingCloud&) = delete;

        //- No copy assignment
        void operator=(const CartesianCollidingCloud&) = delete;


public:

    // Constructors

        //- Construct given carrier gas fields, as CollidingCloud
        CartesianCollidingCloud
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu,
            const dimensionedVector& g,
            bool readFields = true
        );


    //- Destructor
    virtual ~CartesianCollidingCloud() = default;


    // Member Functions

        //- Whether Cartesian sub-cycles are in use for this cloud
        bool cartesianSubCycles() const
        {
            return cartesianSubCycles_;
        }

        //- Evolve the cloud
        void evolve();

        //- Particle motion: Cartesian sub-cycles, or upstream's
        template<class TrackCloudType>
        void motion
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td
        );


    // I-O

        //- Each parcel's pair records in their partners' order (origin
        //  processor, then id): what is written is then a function of the
        //  contacts alone, not of the order the engine visited the pairs
        //  in, so a restart writes what an uninterrupted run writes. The
        //  order means nothing in memory (records are found by partner),
        //  so it is set only here
        void sortPairRecords() const;

        //- Write the parcels' fields, the pair records sorted (the one
        //  output of the records: writeObjects does not write them)
        virtual void writeFields() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CartesianCollidingCloud.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
