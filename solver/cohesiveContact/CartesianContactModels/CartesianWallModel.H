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
    Foam::CartesianWallModel

Group
    fbald cohesiveContact

Description
    The fast path of a wall model for binnedCollision: the wall sites of a
    parcel evaluated at the Cartesian position the engine computes once a
    sub-step. A wall model implements it beside WallModel; the engine calls
    any other wall model through WallModel.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef CartesianWallModel_H
#define CartesianWallModel_H

#include "point.H"
#include "List.H"
#include "WallSiteData.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class CartesianWallModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CartesianWallModel
{
public:

    typedef typename CloudType::parcelType parcelType;


    //- Destructor
    virtual ~CartesianWallModel() = default;


    // Member Functions

        //- Evaluate the flat and sharp wall sites of parcel p at position x
        virtual void evaluateWall
        (
            parcelType& p,
            const point& x,
            const List<point>& flatSitePoints,
            const List<WallSiteData<vector>>& flatSiteData,
            const List<point>& sharpSitePoints,
            const List<WallSiteData<vector>>& sharpSiteData
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
