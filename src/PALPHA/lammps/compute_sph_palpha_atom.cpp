/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU). compute sph/palpha/atom.

   Per-atom SPH state of fix sph/palpha, by keyword. Values are those of
   the last force evaluation (P, c, alpha, solver data) and the state at
   the end of the step (rho, e, alpha_p). Without porosity, alpha and
   alpha_p are 1 and the solver columns 0: nothing is stored for them.
------------------------------------------------------------------------- */

#include "compute_sph_palpha_atom.h"

#include "fix_sph_palpha.h"

#include "host/material_io.h"
#include "physics/strength_kernel.h"

#include "atom.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using F = FixSPHPalpha;

namespace {
constexpr int VON_MISES = -1;    // computed from the S fields, not stored
constexpr int DAMAGE = -2;       // the damage that acts, owned by fix sph/damage (0 without it)
struct Column {
  const char *key;
  int field;
  double fallback;    // value when the field is not stored (no porosity)
};
const Column columns[] = {
    {"rho", F::RHO, 0.0},           {"e", F::ENERGY, 0.0},         {"pressure", F::PRESS, 0.0},
    {"sound", F::SOUND, 0.0},       {"alpha", F::ALPHA, 1.0},      {"alpha_p", F::ALPHA_P, 1.0},
    {"iterations", F::ITER, 0.0},   {"residual", F::RESID, 0.0},   {"flags", F::FLAGS, 0.0},
    {"drho", F::DRHO_C, 0.0},       {"de", F::DE_C, 0.0},
    {"sxx", F::S_XX, 0.0},          {"syy", F::S_YY, 0.0},         {"szz", F::S_ZZ, 0.0},
    {"sxy", F::S_XY, 0.0},          {"sxz", F::S_XZ, 0.0},         {"syz", F::S_YZ, 0.0},
    {"plastic_strain", F::EPS_P, 0.0}, {"yielded", F::YIELDED, 0.0},
    {"von_mises", VON_MISES, 0.0},  {"damage", DAMAGE, 0.0},
};
constexpr int ncolumns = sizeof(columns) / sizeof(columns[0]);
}    // namespace

ComputeSPHPalphaAtom::ComputeSPHPalphaAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vec(nullptr), array(nullptr), fix(nullptr), damage(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute sph/palpha/atom", error);
  for (int iarg = 3; iarg < narg; ++iarg) {
    int k = 0;
    while (k < ncolumns && strcmp(arg[iarg], columns[k].key) != 0) ++k;
    if (k == ncolumns)
      error->all(FLERR,
                 "Unknown compute sph/palpha/atom keyword: {} (allowed: rho, e, pressure, sound, "
                 "alpha, alpha_p, iterations, residual, flags, drho, de, sxx, syy, szz, sxy, sxz, "
                 "syz, plastic_strain, yielded, von_mises, damage)",
                 palpha::io::clip(arg[iarg]));
    what.push_back(k);
  }
  peratom_flag = 1;
  size_peratom_cols = what.size() == 1 ? 0 : static_cast<int>(what.size());
}

ComputeSPHPalphaAtom::~ComputeSPHPalphaAtom()
{
  memory->destroy(vec);
  memory->destroy(array);
}

void ComputeSPHPalphaAtom::init()
{
  auto fixes = modify->get_fix_by_style(palpha_glue::FIX_STYLE);
  if (fixes.empty()) error->all(FLERR, "Compute sph/palpha/atom requires fix sph/palpha");
  fix = dynamic_cast<FixSPHPalpha *>(fixes.front());
  if (!fix) error->all(FLERR, "Compute sph/palpha/atom: fix sph/palpha has an unexpected type");
  auto dfixes = modify->get_fix_by_style(palpha_glue::DAMAGE_STYLE);
  damage = dfixes.empty() ? nullptr : dynamic_cast<FixSPHDamage *>(dfixes.front());
}

void ComputeSPHPalphaAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    if (size_peratom_cols == 0) {
      memory->destroy(vec);
      memory->create(vec, nmax, "sph/palpha/atom:vec");
      vector_atom = vec;
    } else {
      memory->destroy(array);
      memory->create(array, nmax, size_peratom_cols, "sph/palpha/atom:array");
      array_atom = array;
    }
  }
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (size_t k = 0; k < what.size(); ++k) {
    const Column &col = columns[what[k]];
    const double *src = (col.field >= 0 && fix->has(col.field)) ? fix->field(col.field)
        : (col.field == DAMAGE && damage) ? damage->acting() : nullptr;
    const bool vm = col.field == VON_MISES && fix->has(F::S_XX);
    const double *S[6] = {nullptr};
    for (int k = 0; k < 6 && vm; ++k) S[k] = fix->field(F::S_XX + k);
    for (int i = 0; i < nlocal; ++i) {
      double val = (mask[i] & groupbit) ? (src ? src[i] : col.fallback) : 0.0;
      if (vm && (mask[i] & groupbit))
        val = palpha::von_mises_stress(palpha::Sym3{S[0][i], S[1][i], S[2][i], S[3][i], S[4][i], S[5][i]});
      if (size_peratom_cols == 0)
        vec[i] = val;
      else
        array[i][k] = val;
    }
  }
}

double ComputeSPHPalphaAtom::memory_usage()
{
  return static_cast<double>(nmax) * (size_peratom_cols ? size_peratom_cols : 1) * sizeof(double);
}
