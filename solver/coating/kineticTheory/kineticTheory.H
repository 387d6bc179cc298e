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

Description
    Dilute-gas kinetic theory for a trace species in a carrier gas: the
    binary diffusion coefficient (Chapman-Enskog, first approximation, rigid
    spheres) and the impingement flux on a surface. Header only.

    Binary diffusion (the first Chapman-Enskog approximation, Hirschfelder,
    Curtiss and Bird 1954, ch. 8, with the collision integral of rigid
    spheres, 1):

        D = 3/(8 n sigma^2) sqrt(k T/(2 pi mu))

    n = p/(k T) the total number density, sigma = (d1 + d2)/2 the mean
    collision diameter, mu = m1 m2/(m1 + m2) the reduced molecular mass.

    Impingement flux (Hertz-Knudsen), molecules per unit area and time:

        Phi = p_i/sqrt(2 pi m k T)

\*---------------------------------------------------------------------------*/

#ifndef kineticTheory_H
#define kineticTheory_H

#include "scalar.H"
#include "mathematicalConstants.H"
#include "physicoChemicalConstants.H"
#include "fundamentalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheory
{

//- Boltzmann's constant [J/K]
inline scalar kB()
{
    return constant::physicoChemical::k.value();
}

//- Avogadro's number [1/mol]
inline scalar NA()
{
    return constant::physicoChemical::NA.value();
}

//- Mass of one molecule [kg] of molar mass M [kg/mol]
inline scalar molecularMass(scalar M)
{
    return M/NA();
}

//- Binary diffusion coefficient [m2/s] of species 1 in gas 2 at total
//  pressure p [Pa] and temperature T [K]
inline scalar binaryDiffusivity
(
    scalar p,
    scalar T,
    scalar M1,
    scalar d1,
    scalar M2,
    scalar d2
)
{
    const scalar m1 = molecularMass(M1);
    const scalar m2 = molecularMass(M2);
    const scalar mu = m1*m2/(m1 + m2);
    const scalar sigma = 0.5*(d1 + d2);
    const scalar n = p/(kB()*T);

    return
        3.0/(8.0*n*sqr(sigma))
       *Foam::sqrt(kB()*T/(constant::mathematical::twoPi*mu));
}

//- Impingement flux [1/m2/s] of a gas of partial pressure pi [Pa]
inline scalar impingementFlux(scalar pi, scalar T, scalar M)
{
    return
        pi
       /Foam::sqrt(constant::mathematical::twoPi*molecularMass(M)*kB()*T);
}

} // End namespace kineticTheory
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
