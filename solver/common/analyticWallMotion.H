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
    Foam::analyticWallMotion

Description
    What the contact engine needs to know of a wall that moves by a known
    law: where the wall is and how fast it moves at any time (also between
    two fluid steps, at a collision sub-step), and bounds on its excursion
    and speed. A point-displacement condition implements it; the engine
    finds it on the mesh's pointDisplacement field and needs nothing else
    of the condition's library. Header only.

\*---------------------------------------------------------------------------*/

#ifndef analyticWallMotion_H
#define analyticWallMotion_H

#include "pointFields.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class analyticWallMotion Declaration
\*---------------------------------------------------------------------------*/

class analyticWallMotion
{
public:

    //- Destructor
    virtual ~analyticWallMotion() = default;


    // Member Functions

        //- The wall stays within +-amplitude() of its rest position [m]
        virtual scalar amplitude() const = 0;

        //- Before this time the wall is at rest [s]
        virtual scalar startTime() const = 0;

        //- Upper bound of the wall speed at any time [m/s]
        virtual scalar speedBound() const = 0;

        //- Offset from the mesh's wall faces (where the last motion solve
        //  put them) to the wall at time t [m]
        virtual vector offsetVector(const scalar t) const = 0;

        //- Wall velocity at time t [m/s]
        virtual vector velocityVector(const scalar t) const = 0;


    // Lookup

        //- The motion of patch patchi, from the condition of that patch of
        //  the named point field; nullptr where the patch has a condition
        //  without a known law, or the mesh has no such field (static)
        static const analyticWallMotion* find
        (
            const polyMesh& mesh,
            const label patchi,
            const word& fieldName = "pointDisplacement"
        )
        {
            const pointVectorField* fieldPtr =
                mesh.findObject<pointVectorField>(fieldName);
            if (!fieldPtr || patchi < 0)
            {
                return nullptr;
            }
            return dynamic_cast<const analyticWallMotion*>
            (
                &fieldPtr->boundaryField()[patchi]
            );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
