// SPDX-License-Identifier: GPL-2.0-only
// SPDX-FileCopyrightText: 2026 lammps-palpha developers
// Compiled as C++20 (and as C++17 by every test): the physics headers and
// the host parser must build under both standards without warnings.
#include "host/material_io.h"
#include "physics/alpha_rate_kernel.h"
#include "physics/artificial_stress_kernel.h"
#include "physics/damage_kernel.h"
#include "physics/kernel_correction_kernel.h"
#include "physics/alpha_solver_kernel.h"
#include "physics/palpha_kernel.h"
#include "physics/tillotson_kernel.h"
#include "physics/particle_eos_kernel.h"
#include "physics/smoothing_length_kernel.h"
#include "physics/sph_kernel.h"
#include "physics/sph_pair_kernel.h"
#include "physics/sph_step_kernel.h"
#include "physics/stiffness_split_kernel.h"
#include "physics/strength_kernel.h"

int palpha_all_headers_compiled() { return palpha::CRUSH_STEEP; }
