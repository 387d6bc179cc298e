// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of fbald (GNU General Public License v3 or later, LICENSE).

// The coating model (constant/coatingProperties; none when the file is
// absent): the precursor in the gas and each particle's coverage
autoPtr<coatingModel> coatingPtr(coatingModel::New(mesh));
coatingModel& coating = coatingPtr();
