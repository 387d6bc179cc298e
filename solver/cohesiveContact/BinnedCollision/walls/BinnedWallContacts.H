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
    Foam::BinnedWallContacts

Group
    fbald cohesiveContact

Description
    binnedCollision's wall interaction: for each parcel with candidate
    faces (binnedWallCandidates), the wall sites within its effective
    radius, sorted into flat and sharp ones with pairCollision's rules, each
    with the wall data (the boundary value of the field named by the
    engine's entry U, or a vibrating patch's velocity), passed to the wall
    model: through CartesianWallModel with the engine's position where the
    model has that fast path, else through WallModel.

SourceFiles
    BinnedWallContacts.C

\*---------------------------------------------------------------------------*/

#ifndef BinnedWallContacts_H
#define BinnedWallContacts_H

#include "binnedWallCandidates.H"
#include "CartesianWallModel.H"
#include "WallSiteData.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class WallModel;

/*---------------------------------------------------------------------------*\
                     Class BinnedWallContacts Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class BinnedWallContacts
{
    // Private typedefs

        typedef typename CloudType::parcelType parcelType;


    // Private data

        //- A parcel's sites, kept between calls for their storage
        DynamicList<point> flatSitePoints_;
        DynamicList<scalar> flatSiteExclusionDistancesSqr_;
        DynamicList<WallSiteData<vector>> flatSiteData_;
        DynamicList<point> otherSitePoints_;
        DynamicList<scalar> otherSiteDistances_;
        DynamicList<WallSiteData<vector>> otherSiteData_;
        DynamicList<point> sharpSitePoints_;
        DynamicList<scalar> sharpSiteExclusionDistancesSqr_;
        DynamicList<WallSiteData<vector>> sharpSiteData_;


    // Private Member Functions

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

    // Member Functions

        //- Evaluate the wall sites of every parcel with candidate faces
        void evaluate
        (
            const polyMesh& mesh,
            const binnedWallCandidates& candidates,
            const UList<parcelType*>& parcels,
            const UList<point>& positions,
            const WallModel<CloudType>& wallModel,
            const CartesianWallModel<CloudType>* fastWall,
            const word& UName
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BinnedWallContacts.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
