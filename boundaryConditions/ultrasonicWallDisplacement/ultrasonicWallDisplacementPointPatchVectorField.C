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

#include "ultrasonicWallDisplacementPointPatchVectorField.H"
#include "pointPatchFields.H"
#include "pointFields.H"
#include "facePointPatch.H"
#include "SubField.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "polyMesh.H"
#include "mathematicalConstants.H"

using Foam::constant::mathematical::pi;
using Foam::constant::mathematical::twoPi;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ultrasonicWallDisplacementPointPatchVectorField::readEntries
(
    const dictionary& dict
)
{
    amplitude_ = dict.get<scalar>("amplitude");
    if (amplitude_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry amplitude " << amplitude_ << " on patch "
            << patch().name() << " is negative; it must be >= 0 [m]"
            << exit(FatalIOError);
    }

    frequency_ = dict.get<scalar>("frequency");
    if (frequency_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry frequency " << frequency_ << " on patch "
            << patch().name() << " must be > 0 [Hz]"
            << exit(FatalIOError);
    }

    startTime_ = dict.lookupOrDefault<scalar>("startTime", 0);

    rampCycles_ = dict.lookupOrDefault<scalar>("rampCycles", 0);
    if (rampCycles_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry rampCycles " << rampCycles_ << " on patch "
            << patch().name() << " must be >= 0"
            << exit(FatalIOError);
    }

    maxCellFraction_ = dict.lookupOrDefault<scalar>("maxCellFraction", 0.5);
    if (maxCellFraction_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry maxCellFraction " << maxCellFraction_ << " on patch "
            << patch().name() << " must be > 0"
            << exit(FatalIOError);
    }

    minStepsPerPeriod_ =
        dict.lookupOrDefault<scalar>("minStepsPerPeriod", 10);

    if (dict.found("direction"))
    {
        const vector d(dict.get<vector>("direction"));
        if (mag(d) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Entry direction " << d << " on patch "
                << patch().name() << " is a zero vector"
                << exit(FatalIOError);
        }
        direction_ = d/mag(d);
    }
    else
    {
        const polyPatch& pp = refCast<const facePointPatch>(patch()).patch();
        const vector sumSf(gSum(pp.faceAreas()));
        if (mag(sumSf) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Patch " << patch().name() << " has no mean normal"
                << " (zero total face area vector): give a direction entry"
                << exit(FatalIOError);
        }
        direction_ = -sumSf/mag(sumSf);
    }
}


void Foam::ultrasonicWallDisplacementPointPatchVectorField::checkAmplitude
(
    const dictionary& dict
) const
{
    const scalar h = wallCellThickness();

    if (amplitude_ > maxCellFraction_*h)
    {
        FatalIOErrorInFunction(dict)
            << "Entry amplitude " << amplitude_ << " m on patch "
            << patch().name() << " is " << amplitude_/h
            << " of the thinnest wall-adjacent cell (" << h << " m), more"
            << " than maxCellFraction " << maxCellFraction_ << "." << nl
            << "    The moving mesh would fold or flatten cells: refine the"
            << " mesh away from the wall or lower the amplitude."
            << exit(FatalIOError);
    }
}


void Foam::ultrasonicWallDisplacementPointPatchVectorField::envelope
(
    const scalar tau,
    scalar& r,
    scalar& drdt
) const
{
    const scalar tRamp = rampCycles_/frequency_;

    if (tRamp > 0 && tau < tRamp)
    {
        // r = sin^2(pi tau/(2 tRamp)) = (1 - cos(pi tau/tRamp))/2
        const scalar arg = pi*tau/tRamp;
        r = 0.5*(1 - cos(arg));
        drdt = 0.5*pi/tRamp*sin(arg);
    }
    else
    {
        r = 1;
        drdt = 0;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ultrasonicWallDisplacementPointPatchVectorField::
ultrasonicWallDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF
)
:
    fixedValuePointPatchField<vector>(p, iF),
    amplitude_(0),
    frequency_(1),
    startTime_(0),
    direction_(1, 0, 0),
    rampCycles_(0),
    maxCellFraction_(0.5),
    minStepsPerPeriod_(10),
    warnedDeltaT_(-1),
    meshTime_(0)
{}


Foam::ultrasonicWallDisplacementPointPatchVectorField::
ultrasonicWallDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const dictionary& dict
)
:
    fixedValuePointPatchField<vector>(p, iF, dict, false),
    amplitude_(0),
    frequency_(1),
    startTime_(0),
    direction_(1, 0, 0),
    rampCycles_(0),
    maxCellFraction_(0.5),
    minStepsPerPeriod_(10),
    warnedDeltaT_(-1),
    meshTime_(this->internalField().mesh()().time().value())
{
    readEntries(dict);
    checkAmplitude(dict);

    // The motion is analytic: the value is that of the current time
    Field<vector>::operator=(displacementVector(meshTime_));
}


Foam::ultrasonicWallDisplacementPointPatchVectorField::
ultrasonicWallDisplacementPointPatchVectorField
(
    const ultrasonicWallDisplacementPointPatchVectorField& ptf,
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const pointPatchFieldMapper& mapper
)
:
    fixedValuePointPatchField<vector>(ptf, p, iF, mapper),
    amplitude_(ptf.amplitude_),
    frequency_(ptf.frequency_),
    startTime_(ptf.startTime_),
    direction_(ptf.direction_),
    rampCycles_(ptf.rampCycles_),
    maxCellFraction_(ptf.maxCellFraction_),
    minStepsPerPeriod_(ptf.minStepsPerPeriod_),
    warnedDeltaT_(ptf.warnedDeltaT_),
    meshTime_(ptf.meshTime_)
{}


Foam::ultrasonicWallDisplacementPointPatchVectorField::
ultrasonicWallDisplacementPointPatchVectorField
(
    const ultrasonicWallDisplacementPointPatchVectorField& ptf,
    const DimensionedField<vector, pointMesh>& iF
)
:
    fixedValuePointPatchField<vector>(ptf, iF),
    amplitude_(ptf.amplitude_),
    frequency_(ptf.frequency_),
    startTime_(ptf.startTime_),
    direction_(ptf.direction_),
    rampCycles_(ptf.rampCycles_),
    maxCellFraction_(ptf.maxCellFraction_),
    minStepsPerPeriod_(ptf.minStepsPerPeriod_),
    warnedDeltaT_(ptf.warnedDeltaT_),
    meshTime_(ptf.meshTime_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar
Foam::ultrasonicWallDisplacementPointPatchVectorField::displacement
(
    const scalar t
) const
{
    const scalar tau = t - startTime_;
    if (tau < 0)
    {
        return 0;
    }

    scalar r, drdt;
    envelope(tau, r, drdt);

    return amplitude_*r*sin(twoPi*frequency_*tau);
}


Foam::scalar
Foam::ultrasonicWallDisplacementPointPatchVectorField::velocity
(
    const scalar t
) const
{
    const scalar tau = t - startTime_;
    if (tau < 0)
    {
        return 0;
    }

    scalar r, drdt;
    envelope(tau, r, drdt);

    const scalar omega = twoPi*frequency_;

    return amplitude_*(drdt*sin(omega*tau) + r*omega*cos(omega*tau));
}


Foam::scalar
Foam::ultrasonicWallDisplacementPointPatchVectorField::wallCellThickness()
const
{
    const polyPatch& pp = refCast<const facePointPatch>(patch()).patch();
    const scalarField& V = pp.boundaryMesh().mesh().cellVolumes();
    const labelUList& fc = pp.faceCells();
    const scalarField magSf(mag(pp.faceAreas()));

    scalar h = GREAT;
    forAll(fc, facei)
    {
        h = min(h, V[fc[facei]]/max(magSf[facei], VSMALL));
    }

    return returnReduce(h, minOp<scalar>());
}


const Foam::ultrasonicWallDisplacementPointPatchVectorField*
Foam::ultrasonicWallDisplacementPointPatchVectorField::find
(
    const polyMesh& mesh,
    const label patchi,
    const word& fieldName
)
{
    // The interface's lookup, narrowed to this condition
    return dynamic_cast<const ultrasonicWallDisplacementPointPatchVectorField*>
    (
        analyticWallMotion::find(mesh, patchi, fieldName)
    );
}


bool Foam::ultrasonicWallDisplacementPointPatchVectorField::wallMotion
(
    const polyMesh& mesh,
    const label patchi,
    const scalar t,
    vector& offset,
    vector& velocity,
    const word& fieldName
)
{
    const ultrasonicWallDisplacementPointPatchVectorField* wallPtr =
        find(mesh, patchi, fieldName);

    if (!wallPtr)
    {
        return false;
    }

    offset = wallPtr->offsetVector(t);
    velocity = wallPtr->velocityVector(t);

    return true;
}


void Foam::ultrasonicWallDisplacementPointPatchVectorField::updateCoeffs()
{
    if (this->updated())
    {
        return;
    }

    const Time& runTime = this->internalField().mesh()().time();
    const scalar dt = runTime.deltaTValue();
    const scalar stepsPerPeriod = 1/(frequency_*dt);

    if
    (
        stepsPerPeriod < minStepsPerPeriod_
     && mag(dt - warnedDeltaT_) > 1e-6*dt
    )
    {
        warnedDeltaT_ = dt;
        WarningInFunction
            << "Patch " << patch().name() << ": the fluid time step " << dt
            << " s resolves one vibration period (f = " << frequency_
            << " Hz) with " << stepsPerPeriod << " steps, fewer than"
            << " minStepsPerPeriod " << minStepsPerPeriod_ << "." << nl
            << "    Use deltaT <= " << 1/(frequency_*minStepsPerPeriod_)
            << " s." << endl;
    }

    meshTime_ = runTime.value();
    Field<vector>::operator=(displacementVector(meshTime_));

    fixedValuePointPatchField<vector>::updateCoeffs();
}


void Foam::ultrasonicWallDisplacementPointPatchVectorField::write
(
    Ostream& os
) const
{
    pointPatchField<vector>::write(os);
    os.writeEntry("amplitude", amplitude_);
    os.writeEntry("frequency", frequency_);
    os.writeEntry("startTime", startTime_);
    os.writeEntry("direction", direction_);
    os.writeEntry("rampCycles", rampCycles_);
    os.writeEntry("maxCellFraction", maxCellFraction_);
    os.writeEntry("minStepsPerPeriod", minStepsPerPeriod_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePointPatchTypeField
    (
        pointPatchVectorField,
        ultrasonicWallDisplacementPointPatchVectorField
    );
}

// ************************************************************************* //
