#pragma once
// Which DOFs of a controller's DOF set a vehicle's thrusters cannot reach (issue 21, the trap):
// a vehicle with one stern thruster under an [x, y, z, psi] controller would "run" with the
// allocation infeasible in every period. Private to the library (not installed).

#include <vector>

#include "uuvtrack/actuation/thrusters.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The DOFs of `dofs` in which the thrusters cannot produce a generalized force on their own
/// (see the .cpp for the check), in Fossen's order; empty when the layout reaches the set.
std::vector<int> unreachable_dofs(const std::vector<Thruster>& thrusters, DofSet dofs);

/// The DOFs of `dofs` in which the thrusters' configuration matrix has a nonzero row: those
/// some thruster pushes in (for the message: what would reach the others).
std::vector<int> pushed_dofs(const std::vector<Thruster>& thrusters, DofSet dofs);

}  // namespace uuvtrack
