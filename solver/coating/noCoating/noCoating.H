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
    Foam::coatingModels::none

Description
    No precursor and no coverage: the gas and the particles as without the
    coating library.

Usage
    \verbatim
    coating     none;
    \endverbatim

SourceFiles
    noCoating.C

\*---------------------------------------------------------------------------*/

#ifndef noCoating_H
#define noCoating_H

#include "coatingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace coatingModels
{

/*---------------------------------------------------------------------------*\
                           Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public coatingModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the mesh and the coatingProperties dictionary
        none(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual void correct
        (
            cloudType&,
            const volScalarField&,
            const surfaceScalarField&,
            const couplingSmoothing&
        )
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coatingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
