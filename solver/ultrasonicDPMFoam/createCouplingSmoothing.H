// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The smoothing of the coupling fields (constant/couplingProperties; none
// when the file is absent): the volume fraction and the momentum exchange
// are spread over a kernel of a physical width instead of the parcel's cell
autoPtr<couplingSmoothing> couplingSmoothingPtr(couplingSmoothing::New(mesh));
const couplingSmoothing& smoothing = couplingSmoothingPtr();

// A resumed run starts from the state the uninterrupted run had: the first
// step's parcels see the smoothed volume fraction, as every later step's do
// (createFields.H sets it from the cells of the particles' centres), and
// its old time is kept from here, so that the first step's ddt(alphac) is
// taken against the start's field (an old time first asked for after the
// step's update is a copy of the new field: a zero rate, which the
// smoothed field, changing every step, does not have). A run that injects
// its bed in the first step keeps the lazy copy: the packed bed stands for
// one present from the start, not for gas pushed out in one step.
#include "gasVolumeFraction.H"
if (returnReduce(kinematicCloud.size(), sumOp<label>()) > 0)
{
    alphac.oldTime();
}
