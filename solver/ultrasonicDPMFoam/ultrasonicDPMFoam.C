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

Application
    ultrasonicDPMFoam

Group
    fbald solvers

Description
    Transient CFD-DEM solver for a cohesive particle bed in a gas, with a
    moving (vibrating) wall. The gas is incompressible or barotropic
    (constant/gasProperties, libfbaldGasCompressibility).

    Derived from OpenFOAM v1912's DPMDyMFoam: a dynamic mesh carries the
    wall motion into the gas, one kinematic colliding cloud carries the
    particles, and the gas equations carry the cloud's volume fraction.
    The fields and the flux correction are upstream's files
    (createFields.H, createUcf.H, correctPhic.H), included unchanged from
    the source tree. The momentum predictor is the project's own UcEqn.H
    (the explicit forces weighted on the faces as the pressure gradient
    is), and so is the pressure corrector pEqn.H (with the gas model's
    storage term for a compressible gas); this file carries the time loop, so that the
    project's pieces (the cohesive-contact and vibrating-wall libraries, the
    DEM step guard) hook in at the right place.

    The coupling fields (the gas volume fraction, the particles' force
    density and drag coefficient) are smoothed over a kernel of physical
    width where constant/couplingProperties selects it (couplingFields.H,
    libfbaldCouplingSmoothing); without the file they stay in the cell of
    each parcel, as upstream.

    An ALD precursor and each particle's coverage of it follow the gas
    where constant/coatingProperties selects a coating model
    (libfbaldCoating); without the file there is none.

Usage
    ultrasonicDPMFoam [-cloud name] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "ultrasonicWallMotionSolver.H"
#include "pimpleControl.H"
#include "CorrectPhi.H"
#include "basicCartesianCollidingCloud.H"
#include "JKRContactLaw.H"
#include "contactCoeffs.H"
#include "ultrasonicWallDisplacementPointPatchVectorField.H"
#include "meshObjectHold.H"
#include "couplingSmoothing.H"
#include "gasCompressibility.H"
#include "coatingModel.H"
#include "boundedEntry.H"
#include "profiling.H"

// Upstream's createFields.H names the cloud type through this macro: the
// colliding cloud with Cartesian DEM sub-cycles (cartesianSubCycles)
#define basicKinematicTypeCloud basicCartesianCollidingCloud

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM of a cohesive particle bed in an incompressible or"
        " barotropic gas with a vibrating wall (fbald, derived from"
        " DPMDyMFoam)."
    );
    argList::addOption
    (
        "cloud",
        "name",
        "Name of the particle cloud (default: kinematicCloud)"
    );

    #include "postProcess.H"

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "createDyMControls.H"
    #include "createWallVelocity.H"
    #include "createParticleTracking.H"
    #include "createHeldMeshObjects.H"
    #include "createFields.H"
    #include "createUcf.H"
    #include "createCouplingSmoothing.H"
    #include "createGas.H"
    #include "createCoating.H"
    #include "initContinuityErrs.H"

    // Stokes flow: the turbulence model holds only the near-wall distance
    const bool stokesFlow = (continuousPhaseTurbulence->type() == "Stokes");
    Info<< "Gas turbulence model " << continuousPhaseTurbulence->type()
        << (stokesFlow ? ": near-wall distance renewed at write times" : "")
        << nl << endl;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "acousticCourantNo.H"

        continuousPhaseTransport.correct();
        muc = rhoc*continuousPhaseTransport.nu();

        #include "ultrasonicWallVelocity.H"

        #include "demTimeStepGuard.H"

        // Frozen-mesh tracking: the DEM sub-cycles before the mesh moves
        DynamicList<point> cloudPositions;
        if (frozenMeshTracking)
        {
            addProfiling(profCloudFrozen, "fbald::evolveCloud");
            #include "evolveCloudOnFrozenMesh.H"
            endProfiling(profCloudFrozen);
        }
        else
        {
            // Global positions for a topology change (autoMap)
            kinematicCloud.storeGlobalPositions();
        }

        addProfiling(profMoveMesh, "fbald::moveMesh");
        #include "moveMesh.H"
        endProfiling(profMoveMesh);

        #include "relocateCloud.H"

        // Absolute gas flux from the face velocity mapped onto the new mesh
        phic = mesh.Sf() & Ucf;

        if (mesh.changing() && correctPhi)
        {
            #include "correctPhic.H"
        }

        fvc::makeRelative(phic, Uc);

        if (mesh.changing() && checkMeshCourantNo)
        {
            #include "meshCourantNo.H"
        }

        // Upstream's order: the parcels tracked through the moving mesh
        if (!frozenMeshTracking)
        {
            addProfiling(profCloud, "fbald::evolveCloud");
            #include "evolveCloud.H"
            endProfiling(profCloud);
        }
        #include "cloudHealthGuard.H"

        addProfiling(profCoupling, "fbald::couplingFields");
        #include "couplingFields.H"
        endProfiling(profCoupling);

        // Gas: PIMPLE outer loop, PISO pressure correctors
        while (pimple.loop())
        {
            addProfiling(profUcEqn, "fbald::UcEqn");
            #include "UcEqn.H"
            endProfiling(profUcEqn);

            addProfiling(profPressure, "fbald::pressureCorrectors");
            #include "pressureCorrectors.H"
            endProfiling(profPressure);

            #include "correctTurbulence.H"
        }

        if (gas.compressible())
        {
            #include "gasMassBalance.H"
        }

        // The precursor and the particles' coverage, after the gas
        if (coating.active())
        {
            addProfiling(profCoating, "fbald::coating");
            coating.correct(kinematicCloud, alphac, alphacf*phic, smoothing);
        }

        // The cloud's positions file is evaluated as its tracking was: on
        // the mesh held still (a moving-mesh evaluation rebuilds the cell
        // centre another way and is off by ~1 % of the step's point motion)
        {
            const bool wasMoving = mesh.moving(!frozenMeshTracking && mesh.moving());
            runTime.write();
            mesh.moving(wasMoving);
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
