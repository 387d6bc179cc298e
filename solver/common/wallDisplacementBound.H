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
    Foam::wallDisplacementBound

Description
    A mesh-motion solver that can bound, before it moves them, how far each
    mesh point will move from its rest position. With it the contact engine
    lists wall faces with that margin once instead of renewing its lists as
    the walls move. The engine finds it on the mesh (the motion solver is
    the registered dynamicMeshDict) and needs nothing else of the solver's
    library. Header only.

\*---------------------------------------------------------------------------*/

#ifndef wallDisplacementBound_H
#define wallDisplacementBound_H

#include "polyMesh.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class wallDisplacementBound Declaration
\*---------------------------------------------------------------------------*/

class wallDisplacementBound
{
public:

    //- Destructor
    virtual ~wallDisplacementBound() = default;


    // Member Functions

        //- Largest distance each mesh point moves from its rest position [m]
        virtual tmp<scalarField> displacementBound() const = 0;


    // Lookup

        //- The mesh's motion solver where it gives the bound, else nullptr
        static const wallDisplacementBound* find(const polyMesh& mesh)
        {
            return mesh.findObject<wallDisplacementBound>("dynamicMeshDict");
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
