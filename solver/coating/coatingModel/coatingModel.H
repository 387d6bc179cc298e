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
    Foam::coatingModel

Description
    The ALD precursor half-reaction on the particles of a CFD-DEM step: the
    precursor carried by the gas and taken up by the particles' reactive
    sites. A model holds the precursor field and each particle's coverage
    (the fraction of its reactive sites that have reacted) and advances both
    once per fluid step, after the gas.

    The coverage lives in the parcel's tTurb slot: the turbulent-dispersion
    time that only a dispersion model reads (the bed selects none, as its
    Cartesian DEM sub-cycles need). The slot is part of the parcel's
    stream and of its written fields, so the coverage crosses processor
    boundaries and survives restarts with the parcel, bit for bit; the
    models refuse a cloud with a dispersion model. The models also write a
    copy named coverage beside the cloud's fields for readers.

    Selected by the keyword coating in constant/coatingProperties; the file
    is optional and its absence means none.

Usage
    constant/coatingProperties:
    \verbatim
    coating     chemisorption;      // none | chemisorption

    chemisorptionCoeffs
    {
        ...                         // see chemisorption.H
    }
    \endverbatim

SourceFiles
    coatingModel.C

\*---------------------------------------------------------------------------*/

#ifndef coatingModel_H
#define coatingModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "basicKinematicCollidingCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class couplingSmoothing;

/*---------------------------------------------------------------------------*\
                        Class coatingModel Declaration
\*---------------------------------------------------------------------------*/

class coatingModel
{
protected:

    // Protected Data

        //- The gas mesh
        const fvMesh& mesh_;

        //- The model's coefficients (<type>Coeffs)
        const dictionary coeffs_;


public:

    //- The cloud the models work on (the solver's cloud derives from it)
    typedef basicKinematicCollidingCloud cloudType;

    //- Its parcel
    typedef cloudType::parcelType parcelType;


    //- Runtime type information
    TypeName("coatingModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            coatingModel,
            dictionary,
            (const fvMesh& mesh, const dictionary& dict),
            (mesh, dict)
        );


    // Constructors

        //- Construct from the mesh and the coatingProperties dictionary
        coatingModel(const fvMesh& mesh, const dictionary& dict);

        //- No copy construct
        coatingModel(const coatingModel&) = delete;

        //- No copy assignment
        void operator=(const coatingModel&) = delete;


    // Selectors

        //- The model named in constant/coatingProperties (none if absent)
        static autoPtr<coatingModel> New(const fvMesh& mesh);

        //- The model named by the coating entry of dict
        static autoPtr<coatingModel> New
        (
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor
    virtual ~coatingModel() = default;


    // Static Member Functions

        //- A parcel's coverage (its tTurb slot)
        static scalar& coverage(parcelType& p)
        {
            return p.tTurb();
        }

        //- A parcel's coverage (its tTurb slot)
        static scalar coverage(const parcelType& p)
        {
            return p.tTurb();
        }


    // Member Functions

        //- False where nothing is coated
        virtual bool active() const = 0;

        //- One fluid step, after the gas: the particles' uptake from the
        //  precursor at the step's start, then the precursor's transport by
        //  the gas flux alphaPhi (volume fraction times the flux relative
        //  to the mesh) with the uptake as its sink, spread as the coupling
        //  fields are
        virtual void correct
        (
            cloudType& cloud,
            const volScalarField& alphac,
            const surfaceScalarField& alphaPhi,
            const couplingSmoothing& smoothing
        ) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
