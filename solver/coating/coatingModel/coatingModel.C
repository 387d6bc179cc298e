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

#include "coatingModel.H"
#include "optionalDictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(coatingModel, 0);
    defineRunTimeSelectionTable(coatingModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coatingModel::coatingModel
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    coeffs_(dict.subOrEmptyDict(dict.getOrDefault<word>("coating", "none") + "Coeffs"))
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::coatingModel> Foam::coatingModel::New
(
    const fvMesh& mesh
)
{
    return New(mesh, optionalConstantDictionary(mesh, "coatingProperties"));
}


Foam::autoPtr<Foam::coatingModel> Foam::coatingModel::New
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const word modelType(dict.getOrDefault<word>("coating", "none"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown coating " << modelType
            << "; allowed: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    Info<< "Coating: " << modelType << endl;

    return autoPtr<coatingModel>(cstrIter()(mesh, dict));
}


// ************************************************************************* //
