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
    Foam::coatingModels::chemisorption

Description
    Self-limiting first-order chemisorption of a precursor carried by the
    gas (trimethylaluminium, TMA, by default) on the particles' reactive
    sites.

    The precursor is its partial pressure p_i, an ideal trace gas at the
    bed's temperature: its moles per gas volume are p_i/(R T), so the
    conservative transport of p_i with the gas flux is that of its mass
    whatever the carrier's density model, and p_i is what the inlet
    schedule and the impingement flux are written in:

        d(alpha p_i)/dt + div(alphaPhi p_i) - div(alpha D grad p_i) = -S

    alpha the gas volume fraction and alphaPhi the gas flux the pressure
    equation has just made conservative (alpha_f phi, relative to the
    mesh), D the binary diffusion coefficient of the precursor in the
    carrier from kinetic theory at the bed's pressure and temperature
    (kineticTheory.H), S the particles' uptake. Euler in time, so that
    the balance below is the equation's own.

    Each particle's coverage theta (fraction of its sites reacted) follows

        d(theta)/dt = s0 (1 - theta) Phi f / (N_s c),  Phi = p_i/sqrt(2 pi m k T)

    s0 the initial sticking probability, Phi the impingement flux of the
    precursor of its cell, N_s the site density, c the site-density scale
    (below), f the exposed fraction of its surface. The step integrates it
    exactly with p_i of the step's start: theta' = 1 - (1 - theta)
    exp(-k dt), k = s0 Phi f/(N_s c); each reacted site takes one molecule
    out of the gas in the particle's cell (spread as the coupling fields
    are when a smoothing is active), never more than the cell holds.

    Exposure: each contact (a pair or wall collision record) hides the
    spherical cap whose base circle has radius capRadius (the JKR contact
    circle); f = max(0, 1 - n_c (1 - sqrt(1 - (a/R)^2))/2), caps taken as
    disjoint.

    Time scales: the site-density scale c (0, 1] shrinks the sites so that
    a bed saturates within a run; at c = 1 the sites are physical.

    The balance of the run (fed through the inlet patches, left through
    the others, taken up, in the gas) is logged every step in kg.

Usage
    constant/coatingProperties:
    \verbatim
    coating     chemisorption;

    chemisorptionCoeffs
    {
        pressure            1000;       // bed absolute pressure [Pa] (0, 1e7]
        temperature         423;        // [K] (0, 5000]
        // precursor (default: TMA monomer) and carrier (default: N2)
        molarMass           0.07209;    // [kg/mol] (0, 1]
        collisionDiameter   5.4e-10;    // [m] [1e-10, 2e-9]
        carrierMolarMass    0.0280134;  // [kg/mol] (0, 1]
        carrierCollisionDiameter 3.798e-10; // [m] [1e-10, 2e-9]
        // surface
        stickingProbability 1e-3;       // (0, 1]
        siteDensity         5.7e18;     // [1/m2] (0, 1e20]
        siteDensityScale    1;          // (0, 1]
        capRadius           0;          // [m] [0, 1]
        // inlet pulses: partialPressure from pulseStart for pulseDuration,
        // then purgeDuration without; pulses times
        inletPatches        (inlet);
        partialPressure     10;         // [Pa] [0, pressure)
        pulseStart          0;          // [s] [0, inf)
        pulseDuration       1;          // [s] (0, inf)
        purgeDuration       0;          // [s] [0, inf)
        pulses              1;          // >= 1
        initialPartialPressure 0;       // [Pa] [0, pressure), no 0/pPrecursor
        // numerics
        convection          "Gauss vanLeer";
        solver { solver PBiCGStab; preconditioner DILU; tolerance 1e-15; relTol 0; }
    }
    \endverbatim

    All entries are optional (the defaults shown). The field is
    0/pPrecursor where the case has one; otherwise initialPartialPressure,
    fixedValue on the inlet patches, zeroGradient elsewhere.

SourceFiles
    chemisorption.C

\*---------------------------------------------------------------------------*/

#ifndef chemisorption_H
#define chemisorption_H

#include "coatingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace coatingModels
{

/*---------------------------------------------------------------------------*\
                        Class chemisorption Declaration
\*---------------------------------------------------------------------------*/

class chemisorption
:
    public coatingModel
{
    // Private Data

        //- Gas temperature [K] and pressure [Pa]
        const scalar T_;
        const scalar pGas_;

        //- Precursor molar mass [kg/mol] and collision diameter [m]
        const scalar M_;
        const scalar d_;

        //- Carrier molar mass and collision diameter
        const scalar Mc_;
        const scalar dc_;

        //- Sticking probability, site density [1/m2], its scale
        const scalar s0_;
        const scalar Ns_;
        const scalar NsScale_;

        //- Radius of the circle each contact hides [m]
        const scalar capRadius_;

        //- Inlet patches and pulse schedule
        labelList inletPatches_;
        const scalar pIn_;
        const scalar pulseStart_;
        const scalar pulseDuration_;
        const scalar purgeDuration_;
        const label pulses_;

        //- Convection scheme and linear solver controls
        const string convection_;
        const dictionary solverDict_;

        //- Binary diffusion coefficient [m2/s]
        const scalar D_;

        //- Precursor partial pressure [Pa]
        volScalarField pPrecursor_;

        //- Run totals since the start [kg]: fed, left, taken up; the gas's
        //  holding at the start
        scalar fed_;
        scalar left_;
        scalar taken_;
        scalar held0_;
        bool started_;


    // Private Member Functions

        //- Inlet partial pressure at time t
        scalar inletPressure(scalar t) const;

        //- The patch labels of a wordRes entry
        labelList patchLabels(const word& key, const wordList& deflt) const;

        //- Fraction of a particle's surface its contacts leave exposed
        scalar exposedFraction(const parcelType& p) const;

        //- The particles' uptake this step: coverage advanced, the sink
        //  rate density [Pa/s] returned
        tmp<scalarField> uptake
        (
            cloudType& cloud,
            const volScalarField& alphac,
            const couplingSmoothing& smoothing
        );

        //- Coverage copy beside the cloud's fields
        void writeCoverage(const cloudType& cloud) const;


public:

    //- Runtime type information
    TypeName("chemisorption");


    // Constructors

        //- Construct from the mesh and the coatingProperties dictionary
        chemisorption(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~chemisorption() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        //- Binary diffusion coefficient [m2/s]
        scalar diffusivity() const
        {
            return D_;
        }

        virtual void correct
        (
            cloudType& cloud,
            const volScalarField& alphac,
            const surfaceScalarField& alphaPhi,
            const couplingSmoothing& smoothing
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coatingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
