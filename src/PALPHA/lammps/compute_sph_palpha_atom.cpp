/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU). compute sph/palpha/atom.

   Per-atom SPH state of fix sph/palpha, by keyword. Values are those of
   the last force evaluation (P, c, alpha, solver data) and the state at
   the end of the step (rho, e, alpha_p). Without porosity, alpha and
   alpha_p are 1 and the solver columns 0: nothing is stored for them.
   h and neighbors come from the pair's tables: the smoothing length of
   the atom (its type's) and the number of other atoms inside the kernel
   support 2 h_ij, counted on an occasional full neighbour list (requested
   only when neighbors is asked for).
------------------------------------------------------------------------- */

#include "compute_sph_palpha_atom.h"

#include "fix_sph_palpha.h"

#include "host/material_io.h"
#include "physics/strength_kernel.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "palpha_glue.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using F = FixSPHPalpha;

namespace {
constexpr int VON_MISES = -1;    // computed from the S fields, not stored
constexpr int DAMAGE = -2;       // the damage that acts, owned by fix sph/damage (0 without it)
constexpr int SMOOTHING = -3;    // h of the atom (the pair's table)
constexpr int NEIGHBORS = -4;    // other atoms within 2 h_ij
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
    {"h", SMOOTHING, 0.0},          {"neighbors", NEIGHBORS, 0.0},
};
constexpr int ncolumns = sizeof(columns) / sizeof(columns[0]);
}    // namespace

ComputeSPHPalphaAtom::ComputeSPHPalphaAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vec(nullptr), array(nullptr), fix(nullptr), damage(nullptr),
    pinfo(nullptr), want_neighbors(false), list(nullptr), count(nullptr), ncount(0)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute sph/palpha/atom", error);
  for (int iarg = 3; iarg < narg; ++iarg) {
    int k = 0;
    while (k < ncolumns && strcmp(arg[iarg], columns[k].key) != 0) ++k;
    if (k == ncolumns)
      error->all(FLERR,
                 "Unknown compute sph/palpha/atom keyword: {} (allowed: rho, e, pressure, sound, "
                 "alpha, alpha_p, iterations, residual, flags, drho, de, sxx, syy, szz, sxy, sxz, "
                 "syz, plastic_strain, yielded, von_mises, damage, h, neighbors)",
                 palpha::io::clip(arg[iarg]));
    what.push_back(k);
    want_neighbors = want_neighbors || columns[k].field == NEIGHBORS;
  }
  peratom_flag = 1;
  size_peratom_cols = what.size() == 1 ? 0 : static_cast<int>(what.size());
}

ComputeSPHPalphaAtom::~ComputeSPHPalphaAtom()
{
  memory->destroy(vec);
  memory->destroy(array);
  memory->destroy(count);
}

void ComputeSPHPalphaAtom::init()
{
  auto fixes = modify->get_fix_by_style(palpha_glue::FIX_STYLE);
  if (fixes.empty()) error->all(FLERR, "Compute sph/palpha/atom requires fix sph/palpha");
  fix = dynamic_cast<FixSPHPalpha *>(fixes.front());
  if (!fix) error->all(FLERR, "Compute sph/palpha/atom: fix sph/palpha has an unexpected type");
  auto dfixes = modify->get_fix_by_style(palpha_glue::DAMAGE_STYLE);
  damage = dfixes.empty() ? nullptr : dynamic_cast<FixSPHDamage *>(dfixes.front());
  Pair *p = force->pair_match(palpha_glue::PAIR_STYLE, 0);
  int dim = 0;
  const auto *pi = p ? static_cast<const palpha_glue::PairInfo *>(p->extract(palpha_glue::PAIR_INFO, dim)) : nullptr;
  pinfo = pi;
  bool need_pair = want_neighbors;
  for (int k : what) need_pair = need_pair || columns[k].field == SMOOTHING;
  if (need_pair && !(pi && pi->have_materials))
    error->all(FLERR, "Compute sph/palpha/atom keywords h and neighbors require pair_style sph/tillotson/palpha "
                      "with its pair_coeff h");
  // with per-atom h a size list (radius = h): every pair within h_i + h_j
  if (want_neighbors)
    neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL |
                              (pi->h_var ? NeighConst::REQ_SIZE : 0));
}

void ComputeSPHPalphaAtom::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   other atoms (owned or ghost, any group) within the kernel support
   2 h_ij of each owned atom, on positions brought up to date first
------------------------------------------------------------------------- */

void ComputeSPHPalphaAtom::count_neighbors()
{
  if (atom->nmax > ncount) {
    ncount = atom->nmax;
    memory->destroy(count);
    memory->create(count, ncount, "sph/palpha/atom:count");
  }
  comm->forward_comm();
  const auto *pi = static_cast<const palpha_glue::PairInfo *>(pinfo);
  // the ghosts' h from their owners (between runs the pair's last forward
  // communication may be older than the ghosts)
  if (pi->h_var) fix->forward_h("Compute sph/palpha/atom neighbors");
  neighbor->build_one(list);
  const double *H = pi->h_var ? fix->field(F::H) : nullptr;
  const int *type = atom->type;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; ++i) count[i] = 0.0;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int *jl = list->firstneigh[i];
    int n = 0;
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = jl[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double support = 2.0 * palpha_glue::pair_h(*pi, H, type[i], type[j], i, j);
      if (dx * dx + dy * dy + dz * dz < support * support) ++n;
    }
    count[i] = n;
  }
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
  if (want_neighbors) count_neighbors();
  std::vector<double> hval;
  for (int k : what)
    if (columns[k].field == SMOOTHING && hval.empty()) {
      const auto *pi = static_cast<const palpha_glue::PairInfo *>(pinfo);
      hval.resize(nlocal);
      const double *H = pi->h_var ? fix->field(F::H) : nullptr;
      for (int i = 0; i < nlocal; ++i) hval[i] = palpha_glue::atom_h(*pi, H, atom->type[i], i);
    }
  for (size_t k = 0; k < what.size(); ++k) {
    const Column &col = columns[what[k]];
    const double *src = (col.field >= 0 && fix->has(col.field)) ? fix->field(col.field)
        : (col.field == DAMAGE && damage) ? damage->acting()
        : col.field == SMOOTHING ? hval.data()
        : col.field == NEIGHBORS ? count : nullptr;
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
  return static_cast<double>(nmax) * (size_peratom_cols ? size_peratom_cols : 1) * sizeof(double) +
      static_cast<double>(ncount) * sizeof(double);
}
