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

#include "diffusionSweeps.H"
#include "volFields.H"
#include "surfaceFields.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingSmoothings
{
    defineTypeNameAndDebug(diffusionSweeps, 0);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingSmoothings::diffusionSweeps::diffusionSweeps
(
    const fvMesh& mesh,
    const scalar bandwidth
)
:
    MeshObject<fvMesh, GeometricMeshObject, diffusionSweeps>(mesh),
    bandwidth_(bandwidth)
{
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const surfaceScalarField& deltaCoeffs = mesh.nonOrthDeltaCoeffs();
    const surfaceVectorField& Sf = mesh.Sf();
    const surfaceScalarField& magSf = mesh.magSf();
    const scalarField& V = mesh.V();
    const fvBoundaryMesh& patches = mesh.boundary();
    const scalar halfB2(0.5*sqr(bandwidth_));

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        // Face coefficients T_f |Sf| n_d^2/h_f, the face's step count, and
        // each cell's sum of them (positivity)
        scalar nMatch = 0;
        scalarField cellSum(mesh.nCells(), Zero);

        auto faceCoeff = [&](const vector& S, const scalar magS,
                             const scalar delta) -> scalar
        {
            const scalar nd2 = sqr(S[d]/magS);
            const scalar Tf = halfB2 + 1.0/(12*sqr(delta));
            if (nd2 > 0.5)
            {
                const scalar m = Tf*sqr(delta);
                nMatch = max(nMatch, 6*m/(1 + 1/(120*m)));
            }
            return Tf*magS*nd2*delta;
        };

        // Only the faces that carry the direction are swept (on a Cartesian
        // mesh, a third of them)
        DynamicList<label> faces(own.size());
        DynamicList<scalar> coeffs(own.size());
        forAll(own, facei)
        {
            const scalar c =
                faceCoeff(Sf[facei], magSf[facei], deltaCoeffs[facei]);
            if (c != 0)
            {
                faces.append(facei);
                coeffs.append(c);
                cellSum[own[facei]] += c;
                cellSum[nei[facei]] += c;
            }
        }

        sweep& s = sweeps_[d];
        s.coupled.setSize(patches.size());
        forAll(patches, patchi)
        {
            if (!patches[patchi].coupled())
            {
                continue;
            }
            const labelUList& cells = patches[patchi].faceCells();
            s.coupled.set(patchi, new scalarField(cells.size()));
            scalarField& c = s.coupled[patchi];
            forAll(cells, i)
            {
                c[i] = faceCoeff
                (
                    Sf.boundaryField()[patchi][i],
                    magSf.boundaryField()[patchi][i],
                    deltaCoeffs.boundaryField()[patchi][i]
                );
                cellSum[cells[i]] += c[i];
            }
        }

        s.faces.transfer(faces);
        s.coeffs.transfer(coeffs);

        // A direction no face carries (a 2-D mesh's empty one) gets no step
        reduce(nMatch, maxOp<scalar>());
        s.nSteps = 0;
        if (nMatch <= 0)
        {
            continue;
        }
        const scalar outflow = gMax(scalarField(cellSum/V));
        s.nSteps =
            max(label(std::round(nMatch)), label(ceil(2*outflow - SMALL)));

        // The coefficients per step
        const scalar perStep = 1.0/max(s.nSteps, label(1));
        s.coeffs *= perStep;
        forAll(s.coupled, patchi)
        {
            if (s.coupled.set(patchi))
            {
                s.coupled[patchi] *= perStep;
            }
        }
    }
}


// ************************************************************************* //
