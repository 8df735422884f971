/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU). fix sph/palpha.

   Time integration (per step of size dt, a = f/m after all fixes):
     predictor  v_half = v_n + dt/2 a_n,   x_{n+1} = x_n + dt v_half,
                v* = v_half + dt/2 a_n,  rho* = rho_n + dt rho'_n,  e* = e_n + dt e'_n
     force evaluation at (x_{n+1}, v*, rho*, e*)  ->  a*, rho'*, e'*
     corrector  v_{n+1} = v* + dt/2 (a* - a_n),  rho_{n+1} = rho* + dt/2 (rho'* - rho'_n), ...
   i.e. velocity Verlet for x, v and Heun's method for rho, e, both second
   order. The derivatives of the last evaluation are part of the state
   (committed in final_integrate, written to restart files), so a run split
   by `run` or by write_restart/read_restart continues on the same
   trajectory: the setup force evaluation of a new run serves output only.
------------------------------------------------------------------------- */

#include "fix_sph_palpha.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#include "palpha_args.h"
#include "update.h"
#include "utils.h"

#include "host/material_io.h"
#include "physics/alpha_rate_kernel.h"
#include "physics/smoothing_length_kernel.h"
#include "physics/sph_step_kernel.h"
#include "physics/strength_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int SOLID_LAYOUT = palpha_glue::SOLID;
constexpr int IMPLICIT_LAYOUT = palpha_glue::IMPLICIT;
constexpr int RATE_LAYOUT = palpha_glue::RATE;
constexpr int L_ALL = 7, L_POROUS = 6, L_IMPL = 2, L_RATE = 4, L_NONE = 0;
using F = FixSPHPalpha;

// The registry: one row per Field, in Field order.
const F::FieldSpec specs[F::NFIELD] = {
    {"rho", "palpha_rho", L_ALL, 1, F::GHOST_FORWARD, 0},
    {"e", "palpha_e", L_ALL, 1, F::GHOST_NONE, 0},
    {"committed drho/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 0},
    {"committed de/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 0},
    {"committed ax", nullptr, L_ALL, 1, F::GHOST_NONE, 0},
    {"committed ay", nullptr, L_ALL, 1, F::GHOST_NONE, 0},
    {"committed az", nullptr, L_ALL, 1, F::GHOST_NONE, 0},
    {"committed flag", nullptr, L_ALL, 1, F::GHOST_NONE, 0},
    {"pressure", nullptr, L_ALL, 0, F::GHOST_FORWARD, 0},
    {"sound speed", nullptr, L_ALL, 0, F::GHOST_FORWARD, 0},
    {"drho/dt accumulator", nullptr, L_ALL, 0, F::GHOST_REVERSE, 0},
    {"de/dt accumulator", nullptr, L_ALL, 0, F::GHOST_REVERSE, 0},
    {"alpha", "palpha_alpha", L_POROUS, 1, F::GHOST_NONE, 0},
    {"alpha_p", "palpha_alpha_p", L_POROUS, 1, F::GHOST_NONE, 0},
    {"matrix density of the last solve", nullptr, L_IMPL, 1, F::GHOST_NONE, 0},
    {"dalpha/dt", nullptr, L_RATE, 1, F::GHOST_NONE, 0},
    {"rho at step start", nullptr, L_RATE, 1, F::GHOST_NONE, 0},
    {"e at step start", nullptr, L_RATE, 1, F::GHOST_NONE, 0},
    {"trial alpha", nullptr, L_IMPL, 0, F::GHOST_NONE, 0},
    {"trial alpha_p", nullptr, L_IMPL, 0, F::GHOST_NONE, 0},
    {"trial matrix density", nullptr, L_IMPL, 0, F::GHOST_NONE, 0},
    {"solver iterations", nullptr, L_IMPL, 0, F::GHOST_NONE, 0},
    {"solver residual", nullptr, L_IMPL, 0, F::GHOST_NONE, 0},
    {"solver flags", nullptr, L_IMPL, 0, F::GHOST_NONE, 0},
    {"sxx", "palpha_sxx", L_ALL, 1, F::GHOST_FORWARD, 1},
    {"syy", "palpha_syy", L_ALL, 1, F::GHOST_FORWARD, 1},
    {"szz", "palpha_szz", L_ALL, 1, F::GHOST_FORWARD, 1},
    {"sxy", "palpha_sxy", L_ALL, 1, F::GHOST_FORWARD, 1},
    {"sxz", "palpha_sxz", L_ALL, 1, F::GHOST_FORWARD, 1},
    {"syz", "palpha_syz", L_ALL, 1, F::GHOST_FORWARD, 1},
    {"committed dsxx/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 1},
    {"committed dsyy/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 1},
    {"committed dszz/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 1},
    {"committed dsxy/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 1},
    {"committed dsxz/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 1},
    {"committed dsyz/dt", nullptr, L_ALL, 1, F::GHOST_NONE, 1},
    {"dsxx/dt", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"dsyy/dt", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"dszz/dt", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"dsxy/dt", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"dsxz/dt", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"dsyz/dt", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum xx)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum xy)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum xz)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum yx)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum yy)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum yz)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum zx)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum zy)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"retired (velocity gradient sum zz)", nullptr, L_NONE, 0, F::GHOST_NONE, 1},
    {"plastic strain", "palpha_eps_p", L_ALL, 1, F::GHOST_NONE, 1},
    {"yielded", nullptr, L_ALL, 0, F::GHOST_NONE, 1},
    {"h", "palpha_h", L_ALL, 1, F::GHOST_FORWARD, F::NEED_VARH},
    {"h constant K = h rho^(1/d)", nullptr, L_ALL, 1, F::GHOST_NONE, F::NEED_VARH},
    {"x at the last neighbour build", nullptr, L_ALL, 0, F::GHOST_NONE, F::NEED_VARH},
    {"y at the last neighbour build", nullptr, L_ALL, 0, F::GHOST_NONE, F::NEED_VARH},
    {"z at the last neighbour build", nullptr, L_ALL, 0, F::GHOST_NONE, F::NEED_VARH},
    {"h at the last neighbour build", nullptr, L_ALL, 0, F::GHOST_NONE, F::NEED_VARH},
};

// Per-atom restart record, version 2: [size, -2, n, (field id, value) x n].
// Field ids are the Field values; a record written with another closure
// restores the fields both share. (Version 1, a field bit mask, was written
// only by the first plugin; such restart files are refused by the pair.)
constexpr int RESTART_VERSION = 2;
}    // namespace

const F::FieldSpec &FixSPHPalpha::field_spec(int f)
{
  return specs[f];
}

/* ---------------------------------------------------------------------- */

FixSPHPalpha::FixSPHPalpha(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), binding(BIND_FIXED), total_solve(0.0), total_fail(0.0), run_fail(0.0),
    warned(0), pinfo(nullptr), damage(nullptr), pair_seen(nullptr)
{
  rate_alpha_tag = 0.0;
  over_steps = over_max = over_first = 0.0;
  dt_first = 0.0;
  warned_dt = 0;
  dropped[0] = dropped[1] = 0.0;
  damaged_seen = 0.0;
  time_integrate = 1;
  restart_peratom = 1;
  nevery = 1;
  // atoms added after the fix (create_atoms, read_data add, fix deposit/pour)
  // get the material's rest state through set_arrays()
  create_attribute = 1;
  // global vector: the time step and its limits (doc page, "Output info")
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = 0;
  for (int k = 0; k < NLIMIT; ++k) limit[k] = palpha::P_HUGE, limit_tag[k] = 0.0;
  lim_damage = palpha::P_HUGE;
  stats = palpha::solve_stats_zero();

  for (int f = 0; f < NFIELD; ++f) {
    active[f] = 0;
    custom[f] = -1;
    arr[f] = nullptr;
  }

  adapt = 1;
  cfl = 0.3;
  frac_rho = 0.02;
  frac_e = 0.2;
  dalpha_max = 0.02;
  dt_max = 0.0;
  dt_min = 0.0;
  rate_alpha_max = 0.0;

  int iarg = 3;
  auto positive = [&](const char *key) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, std::string("fix sph/palpha ") + key, error);
    const double v = palpha_args::number(FLERR, lmp, "Fix sph/palpha", key, arg[iarg + 1]);
    if (!(v > 0.0))
      error->all(FLERR, "Fix sph/palpha keyword {} must be > 0, got {}", key, arg[iarg + 1]);
    return v;
  };
  while (iarg < narg) {
    if (strcmp(arg[iarg], "adapt") == 0) {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix sph/palpha adapt", error);
      adapt = palpha_args::logical(FLERR, lmp, "Fix sph/palpha", "adapt", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "cfl") == 0) {
      cfl = positive("cfl");
      if (cfl > 1.0) error->all(FLERR, "Fix sph/palpha keyword cfl must be in (0, 1], got {}", cfl);
    } else if (strcmp(arg[iarg], "drho") == 0) {
      frac_rho = positive("drho");
    } else if (strcmp(arg[iarg], "de") == 0) {
      frac_e = positive("de");
    } else if (strcmp(arg[iarg], "dalpha") == 0) {
      dalpha_max = positive("dalpha");
    } else if (strcmp(arg[iarg], "dtmax") == 0) {
      dt_max = positive("dtmax");
    } else if (strcmp(arg[iarg], "dtmin") == 0) {
      dt_min = positive("dtmin");
    } else {
      error->all(FLERR,
                 "Unknown fix sph/palpha keyword: {} (allowed: adapt, cfl, drho, de, dalpha, "
                 "dtmax, dtmin)",
                 palpha::io::clip(arg[iarg]));
    }
    iarg += 2;
  }
  if (dt_max > 0.0 && dt_min > dt_max)
    error->all(FLERR, "Fix sph/palpha: dtmin {} is larger than dtmax {}", dt_min, dt_max);

  // the layout follows the pair style, which must exist with its materials
  if (!force->pair_match(palpha_glue::PAIR_STYLE, 0))
    error->all(FLERR,
               "Fix sph/palpha requires pair_style sph/tillotson/palpha to be defined before "
               "the fix");
  const palpha_glue::PairInfo *pi = info();
  if (!pi->have_materials)
    error->all(FLERR, "Fix sph/palpha requires the pair_coeff * * material line before the fix");
  if (modify->get_fix_by_style(palpha_glue::FIX_STYLE).size() > 0)
    error->all(FLERR, "Only one fix sph/palpha may be defined");

  layout_ = pi->layout;
  strength_ = pi->strength;
  hvar_ = pi->h_var;
  // per-atom h grows the atoms' radii between list builds, which LAMMPS'
  // distance check does not see: this fix asks for the rebuilds itself
  // (post_integrate)
  force_reneighbor = hvar_;
  next_reneighbor = -1;
  comm_forward = hvar_ ? 1 : 0;    // forward_h()
  npersist = 0;
  for (int f = 0; f < NFIELD; ++f) {
    if (!(specs[f].layouts & (1 << layout_))) continue;
    if ((specs[f].needs & NEED_STRENGTH) && !strength_) continue;
    if ((specs[f].needs & NEED_VARH) && !hvar_) continue;
    active[f] = 1;
    npersist += specs[f].persistent;
    if (specs[f].ghost == GHOST_FORWARD) forward.push_back(f);
    if (specs[f].ghost == GHOST_REVERSE) reverse.push_back(f);
  }
  maxexchange = npersist;

  // The state users may read and set with standard commands (set, dump
  // custom, compute property/atom) is held in atom custom vectors. Under
  // KOKKOS those are Kokkos-managed views that only a Kokkos style may grow,
  // so this CPU fix keeps them private there (the state stays reachable
  // through compute sph/palpha/atom).
  for (int f = 0; f < NFIELD && !lmp->kokkos; ++f) {
    if (!active[f] || !specs[f].custom) continue;
    int flag, cols;
    if (atom->find_custom(specs[f].custom, flag, cols) >= 0)
      error->all(FLERR, "Fix sph/palpha: per-atom property {} already exists", specs[f].custom);
    custom[f] = atom->add_custom(specs[f].custom, 1, 0);
  }

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) init_atom(i);
}

/* ---------------------------------------------------------------------- */

FixSPHPalpha::~FixSPHPalpha()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  for (int f = 0; f < NFIELD; ++f) {
    if (!active[f]) continue;
    if (custom[f] >= 0)
      atom->remove_custom(custom[f], 1, 0);
    else
      memory->destroy(arr[f]);
  }
}

int FixSPHPalpha::setmask()
{
  int mask = INITIAL_INTEGRATE | FINAL_INTEGRATE | END_OF_STEP;
  // (pre_exchange: only for setup_pre_exchange, where h is set before the
  // setup's exchange, borders and list build)
  if (hvar_) mask |= PRE_EXCHANGE | POST_INTEGRATE | POST_NEIGHBOR;
  return mask;
}

void FixSPHPalpha::post_constructor()
{
  refresh_custom();
}

/* ----------------------------------------------------------------------
   the pair's tables (the pair style may be replaced after the fix was
   defined: always the current one)
------------------------------------------------------------------------- */

const palpha_glue::PairInfo *FixSPHPalpha::info()
{
  // cached per pair object and style (init_atom runs for every created atom)
  if (pinfo && force->pair == pair_seen && force->pair_style && pair_style_seen == force->pair_style)
    return pinfo;
  Pair *p = force->pair_match(palpha_glue::PAIR_STYLE, 0);
  int dim = 0;
  pinfo = p ? static_cast<const palpha_glue::PairInfo *>(p->extract(palpha_glue::PAIR_INFO, dim)) : nullptr;
  if (!pinfo) error->all(FLERR, "Fix sph/palpha requires pair_style sph/tillotson/palpha");
  pair_seen = force->pair;
  pair_style_seen = force->pair_style ? force->pair_style : "";
  return pinfo;
}

/* ---------------------------------------------------------------------- */

void FixSPHPalpha::init()
{
  // the predictor-corrector and the per-step state update assume one force
  // evaluation per step; under rRESPA the atoms would never move
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix sph/palpha does not support run_style {}: use run_style verlet",
               update->integrate_style);
  if (!adapt && !(update->dt > 0.0))
    error->all(FLERR, "Fix sph/palpha adapt no: the time step of the timestep command must be > 0, got {}",
               update->dt);
  const palpha_glue::PairInfo *pi = info();
  if (pi->layout != layout_)
    error->all(FLERR,
               "Fix sph/palpha was defined for porosity closure {} but the pair style now uses "
               "porosity {}: define the fix after the final pair_style",
               palpha_glue::layout_name(layout_), pi->closure);
  if (pi->strength != strength_)
    error->all(FLERR,
               "Fix sph/palpha was defined {} strength but the pair style now has {}: define the fix "
               "after the final pair_style and pair_coeff",
               strength_ ? "with" : "without", pi->strength ? "strength" : "none");
  if (pi->h_var != hvar_)
    error->all(FLERR,
               "Fix sph/palpha was defined with h {} but the pair style now has h {}: define the fix "
               "after the final pair_style",
               hvar_ ? "variable" : "fixed", pi->h_var ? "variable" : "fixed");
  if (layout_ == RATE_LAYOUT) {
    if (!(dalpha_max > 0.0)) error->all(FLERR, "Fix sph/palpha dalpha must be > 0");
  }
  auto dfixes = modify->get_fix_by_style(palpha_glue::DAMAGE_STYLE);
  damage = dfixes.empty() ? nullptr : dynamic_cast<FixSPHDamage *>(dfixes.front());
  if (adapt) refuse_fixed_step_fixes();
  report_dropped_state();
  refresh_custom();
  if (hvar_) {
    if (!atom->radius_flag)
      error->all(FLERR, "Fix sph/palpha: h variable needs atom_style sphere (the radius holds h)");
    // the rebuild check of post_integrate sees the atoms as the fixes before
    // it in the post_integrate list leave them; one after it that moves atoms
    // there (fix wall/reflect) would escape the check
    bool after = false;
    for (int k = 0; k < modify->nfix; ++k) {
      Fix *f = modify->fix[k];
      if (f == this) {
        after = true;
        continue;
      }
      if (after && (modify->fmask[k] & POST_INTEGRATE) && comm->me == 0)
        error->warning(FLERR,
                       "Fix sph/palpha with h variable: fix {} ({}) acts in post_integrate after it; atoms it "
                       "moves there are not seen by the neighbour-list rebuild check (define it before fix "
                       "sph/palpha)",
                       f->id, f->style);
    }
  }
  // a state set by hand (set, Python) is checked before any force sees it
  scan_state();
}

/* ----------------------------------------------------------------------
   LAMMPS fixes that assume the time step of init: fix deform moves the box
   by (steps since the run began) times the current dt, so a step that
   changes every step gives another strain rate in simulated time than
   asked for (the box is off by the ratio of the current dt to the mean
   one); a second time-step controller fights this one. fix move refuses a
   new step itself (reset_dt).
------------------------------------------------------------------------- */

void FixSPHPalpha::refuse_fixed_step_fixes()
{
  for (auto &f : modify->get_fix_list()) {
    if (f == this) continue;
    if (utils::strmatch(f->style, "^deform"))
      error->all(FLERR,
                 "Fix sph/palpha adapt yes changes the time step every step, but fix {} ({}) moves the box by "
                 "step count with the time step of the run's start: the strain rate in simulated time would "
                 "not be the one asked for. Use 'fix {} ... adapt no' with a fixed 'timestep' (below the "
                 "Courant limit: thermo keyword f_{}[2], or run 0 with adapt yes to see it)",
                 f->id, f->style, id, id);
    if (utils::strmatch(f->style, "^dt/reset") || utils::strmatch(f->style, "^smd/adjust_dt"))
      error->all(FLERR,
                 "Fix sph/palpha adapt yes sets the time step itself; fix {} ({}) would set it too. Remove one of "
                 "them, or use 'fix {} ... adapt no'",
                 f->id, f->style, id);
  }
}

/* ----------------------------------------------------------------------
   state a restart file held that the current pair settings do not use
   (counted by unpack_restart), and damage that a removed fix sph/damage
   leaves behind: said once, at the next init
------------------------------------------------------------------------- */

void FixSPHPalpha::report_dropped_state()
{
  double all[2] = {0.0, 0.0};
  MPI_Allreduce(dropped, all, 2, MPI_DOUBLE, MPI_SUM, world);
  dropped[0] = dropped[1] = 0.0;
  if (comm->me == 0) {
    if (all[0] > 0.0)
      error->warning(FLERR,
                     "Fix sph/palpha: the restart file holds a deviatoric stress or plastic strain for {:.0f} atoms, "
                     "but the pair style has strength no: they are dropped and these atoms start this run "
                     "unstressed (pair_style ... strength yes keeps them)",
                     all[0]);
    if (all[1] > 0.0)
      error->warning(FLERR,
                     "Fix sph/palpha: the restart file holds a distension alpha > 1 for {:.0f} atoms, but the pair "
                     "style has porosity none: their porosity is dropped (the matrix density is their bulk density)",
                     all[1]);
    if (!damage && damaged_seen > 0.0)
      error->warning(FLERR,
                     "Fix sph/palpha: fix sph/damage was removed, and with it the damage of {:.0f} atoms: they are "
                     "intact from now on (pressure and deviator no longer scaled by damage; compute "
                     "sph/palpha/atom damage reports 0). Keep the fix to keep the damage",
                     damaged_seen);
  }
  if (!damage) damaged_seen = 0.0;
}

/* ----------------------------------------------------------------------
   h of every atom from its density (a density set by hand moves it too),
   the first time from the type's h or from eta (m/rho)^(1/d), before the
   setup's exchange, borders and list build (under KOKKOS this hook is
   wrapped by the host/device synchronisation of the radius; init() is not)
------------------------------------------------------------------------- */

void FixSPHPalpha::setup_pre_exchange()
{
  if (!hvar_) return;
  refresh_custom();
  const palpha_glue::PairInfo *pi = info();
  const int dim = domain->dimension;
  int nclamp = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    const bool fresh = !(arr[HK][i] > 0.0);
    // density summation: rho between runs is the sum over h as it was (the
    // h of the last evaluation, restart included); a new h would change it
    if (pi->density_sum && !fresh && arr[H][i] > 0.0) {
      atom->radius[i] = arr[H][i];
      continue;
    }
    set_h(i, fresh);
    if (fresh && arr[RHO][i] >= palpha::RHO_TINY) {
      // the unclamped initial h, strictly outside the bounds
      const double raw = arr[HK][i] / palpha::dim_root(dim, arr[RHO][i]);
      if (raw > pi->h_max || raw < pi->h_min) ++nclamp;
    }
  }
  int all = 0;
  MPI_Allreduce(&nclamp, &all, 1, MPI_INT, MPI_SUM, world);
  if (all > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/palpha: {} atoms start with h at a bound (h_min {:g}, h_max {:g}): their h from "
                   "h_init is outside [h_min, h_max]",
                   all, pi->h_min, pi->h_max);
}

/* ----------------------------------------------------------------------
   per-atom h (smoothing_length_kernel.h): h = K rho^(-1/d) within the
   bounds, with K fixed per atom when it is first needed; the atom's radius
   carries h into the size neighbour list
------------------------------------------------------------------------- */

void FixSPHPalpha::set_h(int i, bool fresh)
{
  const palpha_glue::PairInfo *pi = info();
  const int dim = domain->dimension;
  const int t = atom->type[i];
  if (fresh) {
    arr[HK][i] = pi->h_eta > 0.0
        ? palpha::smoothing_length_constant_eta(dim, pi->h_eta, atom->rmass ? atom->rmass[i] : atom->mass[t])
        : palpha::smoothing_length_constant(dim, pi->pairs[t * (pi->ntypes + 1) + t].k.h, arr[RHO][i]);
  }
  arr[H][i] = palpha::smoothing_length(dim, arr[HK][i], arr[RHO][i], pi->h_min, pi->h_max);
  atom->radius[i] = arr[H][i];
}

/* ----------------------------------------------------------------------
   after every fix has moved the atoms (and this one has predicted rho):
   h of the evaluation, and a list rebuild when some pair within
   h_i + h_j could be missing from the list (smoothing_length_kernel.h,
   neighbour_drift): 2 max(drift) + (change of the periodic box) > skin
------------------------------------------------------------------------- */

void FixSPHPalpha::post_integrate()
{
  refresh_custom();
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const palpha_glue::PairInfo *pi = info();
  const int dim = domain->dimension;
  double dmax = 0.0, floor_tag = -palpha::P_HUGE;    // (minus the smallest ID of an atom held at h_min)
  for (int i = 0; i < nlocal; ++i) {
    set_h(i, !(arr[HK][i] > 0.0));    // (an atom added in this run gets its initial h)
    const double d = palpha::neighbour_drift(x[i][0] - arr[XB][i], x[i][1] - arr[YB][i], x[i][2] - arr[ZB][i],
                                             arr[H][i], arr[HB][i]);
    if (d > dmax) dmax = d;    // (NaN: left to the state check, which names the atom)
    if (!(warned_dt & 4) && arr[RHO][i] >= palpha::RHO_TINY &&
        arr[HK][i] / palpha::dim_root(dim, arr[RHO][i]) < pi->h_min)
      floor_tag = std::max(floor_tag, -static_cast<double>(atom->tag[i]));
  }
  double mine[2] = {dmax, floor_tag}, both[2];
  MPI_Allreduce(mine, both, 2, MPI_DOUBLE, MPI_MAX, world);
  const double all = both[0];
  if (both[1] > -palpha::P_HUGE) {
    // h would leave its band at the bottom: the atom is compressed beyond any
    // shock of the model, or its mass does not match its density
    warned_dt |= 4;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix sph/palpha: the h of atom {} (and maybe others) is held at h_min {:g} m at step {}: its "
                     "density asks for a smaller h (a collapsing h under density summation, or a mass that does "
                     "not match the density); this is reported once per run",
                     static_cast<bigint>(-both[1]), pi->h_min, update->ntimestep);
  }
  // the images across periodic boundaries move with the box (fix deform):
  // bound their shift by the change of the box corners and tilts, times the
  // number of periods an image can lie away (more than one when the ghost
  // cutoff exceeds the box)
  double box = 0.0;
  if (domain->box_change) {
    const int per[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
    int nimg = 1;
    for (int k = 0; k < 3; ++k) {
      const int n = per[k] ? static_cast<int>(std::ceil(neighbor->cutneighmax / domain->prd[k])) : 1;
      box += n * (std::fabs(domain->boxlo[k] - box_build[k]) + std::fabs(domain->boxhi[k] - box_build[3 + k]));
      nimg = std::max(nimg, n);
    }
    if (domain->triclinic)
      box += nimg * (std::fabs(domain->xy - box_build[6]) + std::fabs(domain->xz - box_build[7]) +
                     std::fabs(domain->yz - box_build[8]));
  }
  if (2.0 * all + box > neighbor->skin) next_reneighbor = update->ntimestep;
}

void FixSPHPalpha::forward_h(const char *who)
{
  if (!hvar_) return;
  refresh_custom();
  int unset = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (!(arr[H][i] > 0.0)) unset = 1;
  int any = 0;
  MPI_Allreduce(&unset, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "{}: the per-atom h (h variable) is set at the start of the first run; run 0 sets it", who);
  comm->forward_comm(this);
}

int FixSPHPalpha::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  for (int k = 0; k < n; ++k) buf[k] = arr[H][list[k]];
  return n;
}

void FixSPHPalpha::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; ++k) arr[H][first + k] = buf[k];
}

void FixSPHPalpha::setup_post_neighbor()
{
  post_neighbor();
}

void FixSPHPalpha::post_neighbor()
{
  refresh_custom();
  double **x = atom->x;
  const double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; ++i) {
    arr[XB][i] = x[i][0];
    arr[YB][i] = x[i][1];
    arr[ZB][i] = x[i][2];
    arr[HB][i] = radius[i];    // the radius the list was built with
  }
  for (int k = 0; k < 3; ++k) {
    box_build[k] = domain->boxlo[k];
    box_build[3 + k] = domain->boxhi[k];
  }
  box_build[6] = domain->xy;
  box_build[7] = domain->xz;
  box_build[8] = domain->yz;
}

void FixSPHPalpha::refresh_custom()
{
  for (int f = 0; f < NFIELD; ++f)
    if (active[f] && custom[f] >= 0) arr[f] = atom->dvector[custom[f]];
}

/* ----------------------------------------------------------------------
   default state of a new atom: at rest, e = 0, bulk density rho_s0/alpha0
------------------------------------------------------------------------- */

void FixSPHPalpha::init_atom(int i)
{
  const palpha_glue::PairInfo *pi = info();
  if (!pi->have_materials)
    error->one(FLERR, "Fix sph/palpha: atom {} was created before the materials were set (pair_coeff * * FILE ...)",
               atom->tag[i]);
  const palpha::Material &m = pi->types[atom->type[i]].mat;
  const bool porous = layout_ != SOLID_LAYOUT && m.por.crush != palpha::CRUSH_NONE;
  const double a0 = porous ? m.por.alpha0 : 1.0;
  for (int f = 0; f < NFIELD; ++f)
    if (active[f]) arr[f][i] = 0.0;
  arr[RHO][i] = m.eos.rho0 / a0;
  if (active[ALPHA]) arr[ALPHA][i] = arr[ALPHA_P][i] = a0;
  if (active[ALPHA_T]) arr[ALPHA_T][i] = arr[ALPHA_P_T][i] = a0;
}

namespace {
const char *limit_name(int which);
}

/* ---------------------------------------------------------------------- */

void FixSPHPalpha::setup(int /*vflag*/)
{
  refresh_custom();
  warned = 0;
  warned_dt = 0;
  run_fail = stats.nfail;    // the setup evaluation belongs to this run
  // A first run takes its step from the setup evaluation; a continued run
  // (restart, or a second `run`) keeps the step it had, so that it stays on
  // the trajectory of an uninterrupted run.
  int fresh = 0;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i)
    if ((atom->mask[i] & groupbit) && arr[VALID][i] == 0.0) fresh = 1;
  int any;
  MPI_Allreduce(&fresh, &any, 1, MPI_INT, MPI_MAX, world);
  rate_alpha_max = 0.0;
  const double dt = compute_dt();
  // (an empty scene has no trajectory to continue: it takes its step too)
  if (adapt && (any || atom->natoms == 0)) {
    apply_dt(dt);
  } else if (adapt && dt < 0.5 * update->dt) {
    // the state was changed between runs (set, velocity, displace_atoms):
    // the step kept would be unstable for it. (An unchanged state gives the
    // step of the uninterrupted run up to round-off, far above the half.)
    if (comm->me == 0)
      utils::logmesg(lmp, "Fix sph/palpha: the state needs a time step of {:.6g} (the {} limit), less than half the "
                          "step {:.6g} the last run ended with: this run starts with the new step\n",
                     dt, limit_name(binding), update->dt);
    apply_dt(dt);
  }
  if (!(dt_first > 0.0)) dt_first = update->dt;
}

/* ---------------------------------------------------------------------- */

void FixSPHPalpha::initial_integrate(int /*vflag*/)
{
  refresh_custom();
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt, hdt = 0.5 * dt;
  double *rho = arr[RHO], *e = arr[ENERGY], *drc = arr[DRHO_C], *dec = arr[DE_C];
  double *ax = arr[AX], *ay = arr[AY], *az = arr[AZ], *valid = arr[VALID];

  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (valid[i] == 0.0) {
      // first step of this atom: derivatives of the setup evaluation
      const double im = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
      ax[i] = f[i][0] * im;
      ay[i] = f[i][1] * im;
      az[i] = f[i][2] * im;
      drc[i] = arr[DRHO][i];
      dec[i] = arr[DE][i];
      if (active[DALPHA]) arr[DALPHA][i] = 0.0;
      if (strength_)
        for (int k = 0; k < 6; ++k) arr[DSC_XX + k][i] = arr[DS_XX + k][i];
      valid[i] = 1.0;
    }
    v[i][0] += hdt * ax[i];
    v[i][1] += hdt * ay[i];
    v[i][2] += hdt * az[i];
    x[i][0] += dt * v[i][0];
    x[i][1] += dt * v[i][1];
    x[i][2] += dt * v[i][2];
    v[i][0] += hdt * ax[i];
    v[i][1] += hdt * ay[i];
    v[i][2] += hdt * az[i];
    if (layout_ == RATE_LAYOUT) {
      // the rate closure integrates alpha from the exact start state: at rest
      // (P = 0) a start rebuilt as rho_{n+1} - dt rho' would put P at +-round-off,
      // on either side of the elastic/tension switch of the rate
      arr[RHO_N][i] = rho[i];
      arr[E_N][i] = e[i];
    }
    rho[i] += dt * drc[i];
    e[i] += dt * dec[i];
    if (strength_)
      for (int k = 0; k < 6; ++k) arr[S_XX + k][i] += dt * arr[DSC_XX + k][i];
    // (rate closure: the pair predicts alpha + dt dalpha/dt itself, so that
    // nothing transient has to survive the atom exchange before the force)
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHPalpha::final_integrate()
{
  refresh_custom();
  double **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt, hdt = 0.5 * dt;
  double *rho = arr[RHO], *e = arr[ENERGY], *drc = arr[DRHO_C], *dec = arr[DE_C];
  double *ax = arr[AX], *ay = arr[AY], *az = arr[AZ];
  const double *drho = arr[DRHO], *de = arr[DE];
  const palpha_glue::PairInfo *pi = info();
  const double *dmg = damage ? damage->acting() : nullptr;    // the yield of damaged material
  double ramax = 0.0, atag = 0.0;
  // density summation: rho is that of the positions x_{n+1} (the pair summed
  // it in this step's force evaluation); the corrector would only move it off
  const bool rho_corrector = !pi->density_sum;

  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double im = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    const double a0 = f[i][0] * im, a1 = f[i][1] * im, a2 = f[i][2] * im;
    v[i][0] += hdt * (a0 - ax[i]);
    v[i][1] += hdt * (a1 - ay[i]);
    v[i][2] += hdt * (a2 - az[i]);
    ax[i] = a0;
    ay[i] = a1;
    az[i] = a2;
    const double rdot = 0.5 * (drc[i] + drho[i]), edot = 0.5 * (dec[i] + de[i]);
    if (rho_corrector) rho[i] += hdt * (drho[i] - drc[i]);
    e[i] += hdt * (de[i] - dec[i]);
    drc[i] = drho[i];
    dec[i] = de[i];

    if (layout_ == IMPLICIT_LAYOUT) {
      const double da = std::fabs(arr[ALPHA_T][i] - arr[ALPHA][i]);
      if (da > ramax) ramax = da, atag = static_cast<double>(atom->tag[i]);
      arr[ALPHA][i] = arr[ALPHA_T][i];
      arr[ALPHA_P][i] = arr[ALPHA_P_T][i];
      arr[RHO_S][i] = arr[RHO_S_T][i];
    } else if (layout_ == RATE_LAYOUT) {
      const palpha::Material &m = pi->types[type[i]].mat;
      if (m.por.crush != palpha::CRUSH_NONE) {
        const palpha::AlphaRateStep s =
            palpha::alpha_rate_step(m, arr[ALPHA][i], arr[ALPHA_P][i], arr[RHO_N][i],
                                    arr[E_N][i], rdot, edot, dt, pi->rate_dalpha, pi->rate_substeps);
        const double da = s.alpha - arr[ALPHA][i];
        if (std::fabs(da) > ramax) ramax = std::fabs(da), atag = static_cast<double>(atom->tag[i]);
        arr[DALPHA][i] = dt > 0.0 ? da / dt : 0.0;
        arr[ALPHA][i] = s.alpha;
        arr[ALPHA_P][i] = s.alpha_p;
        if (s.substeps < 0) {
          // invalid rate input: state unchanged, counted like a failed evaluation
          stats.nfail += 1.0;
          stats.fail_tag = std::min(stats.fail_tag, static_cast<double>(atom->tag[i]));
          total_fail += 1.0;
          run_fail += 1.0;
        }
      }
    }
    if (strength_) {
      // Heun corrector for S, then the radial return onto the yield surface
      // of the corrected state (P of the evaluation, e and alpha committed)
      for (int k = 0; k < 6; ++k) {
        arr[S_XX + k][i] += hdt * (arr[DS_XX + k][i] - arr[DSC_XX + k][i]);
        arr[DSC_XX + k][i] = arr[DS_XX + k][i];
      }
      const palpha::Sym3 S = {arr[S_XX][i], arr[S_YY][i], arr[S_ZZ][i], arr[S_XY][i], arr[S_XZ][i], arr[S_YZ][i]};
      const palpha::YieldUpdate y = palpha::yield_update(pi->types[type[i]].mat.str, S, arr[PRESS][i], e[i],
                                                         active[ALPHA] ? arr[ALPHA][i] : 1.0,
                                                         dmg ? dmg[i] : 0.0);
      arr[YIELDED][i] = y.yielded;
      if (y.yielded) {
        arr[S_XX][i] = y.S.xx;
        arr[S_YY][i] = y.S.yy;
        arr[S_ZZ][i] = y.S.zz;
        arr[S_XY][i] = y.S.xy;
        arr[S_XZ][i] = y.S.xz;
        arr[S_YZ][i] = y.S.yz;
        arr[EPS_P][i] += y.dplastic;
      }
    }
  }
  rate_alpha_max = dt > 0.0 ? ramax / dt : 0.0;
  rate_alpha_tag = atag;
}

/* ---------------------------------------------------------------------- */

void FixSPHPalpha::end_of_step()
{
  // every step: the state check and the limits (reported also with adapt no)
  const double dt = compute_dt();
  if (adapt) apply_dt(dt);
}

// The failures of the run, reported once, summed over ranks.
void FixSPHPalpha::post_run()
{
  if (over_steps > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/palpha adapt no: the fixed time step {:.6g} exceeded the Courant limit (at Courant number "
                   "1) in {:.0f} steps of this run, first at step {:.0f}, by up to {:.3g} times: the integration may "
                   "be unstable. Use a smaller timestep",
                   update->dt, over_steps, over_first, over_max);
  over_steps = over_max = over_first = 0.0;
  if (damage) {
    const double *D = damage->acting();
    double n = 0.0;
    if (D)
      for (int i = 0; i < atom->nlocal; ++i) n += D[i] > 0.0 ? 1.0 : 0.0;
    MPI_Allreduce(&n, &damaged_seen, 1, MPI_DOUBLE, MPI_SUM, world);
  }
  double all = 0.0;
  MPI_Allreduce(&run_fail, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (all > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair sph/tillotson/palpha: {:.0f} porosity/EOS evaluations failed in this run "
                   "(defined state P = 0 for those atoms; compute sph/palpha/solver counts them)",
                   all);
  run_fail = 0.0;
  // kernel-correction fall-backs (counted by the pair, which cannot tell when a run ends)
  const palpha_glue::PairInfo *pi = info();
  if (pi->correction_fallbacks) {
    double nf = 0.0;
    MPI_Allreduce(pi->correction_fallbacks, &nf, 1, MPI_DOUBLE, MPI_SUM, world);
    *pi->correction_fallbacks = 0.0;
    if (nf > 0.0 && comm->me == 0)
      error->warning(FLERR,
                     "Pair sph/tillotson/palpha: kernel correction fell back to the uncorrected "
                     "gradient {:.0f} times in this run (atom-evaluations with a singular or ill-conditioned "
                     "correction matrix: too few or collinear neighbours)",
                     nf);
  }
}

void FixSPHPalpha::record_evaluation(const palpha::SolveStats &s)
{
  stats = s;
  total_solve += s.nsolve;
  total_fail += s.nfail;
  run_fail += s.nfail;
}

/* ----------------------------------------------------------------------
   One pass over the owned atoms: the state check and the time-step limits.

   State check (palpha::state_defect): x, v, e (and alpha, alpha_p) finite
   and RHO_TINY <= rho < inf for every atom of the group. A state outside
   that has no pressure and would spread 0/0 or Inf to the neighbours
   through the pair force; the run stops with an error naming the atom
   with the smallest ID (the same on any number of ranks). The EOS rejects
   finite states outside its domain (omega <= 0) on its own: those get the
   defined state of the pair style, and the first of them in a run is
   reported here, once, from rank 0.

   Limits (physics/sph_step_kernel.h): Courant factor times the signal
   bound of the last force evaluation, the relative change of rho and e per
   step, and the change of alpha per step.
------------------------------------------------------------------------- */

void FixSPHPalpha::scan_state()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag;
  double **x = atom->x, **v = atom->v;
  const double *rho = arr[RHO], *e = arr[ENERGY], *drho = arr[DRHO], *de = arr[DE];
  const double *alpha = active[ALPHA] ? arr[ALPHA] : nullptr;
  const double *alpha_p = active[ALPHA_P] ? arr[ALPHA_P] : nullptr;
  const palpha_glue::PairInfo *pi = info();
  const palpha_glue::TypeTable *tt = pi->types;
  const double big = palpha::P_HUGE;
  double lim_rho = big, lim_e = big;
  tagint tag_rho = 0, tag_e = 0;
  double bad = big;    // smallest ID with an invalid state (as a double: exact below 2^53)
  int bad_what = 0, bad_i = -1, bad_comp = 0;

  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    int what = palpha::state_defect(rho[i], e[i], x[i], v[i], alpha ? alpha + i : nullptr,
                                    alpha_p ? alpha_p + i : nullptr);
    int comp = 0;
    if (what == palpha::STATE_OK && strength_) {
      const double S6[6] = {arr[S_XX][i], arr[S_YY][i], arr[S_ZZ][i], arr[S_XY][i], arr[S_XZ][i], arr[S_YZ][i]};
      comp = palpha::stress_defect(S6, rho[i]);
      if (comp >= 0) what = palpha::STATE_S;
    }
    if (what != palpha::STATE_OK) {
      if (static_cast<double>(tag[i]) < bad)
        bad = static_cast<double>(tag[i]), bad_what = what, bad_i = i, bad_comp = comp;
      continue;
    }
    const double dr = palpha::density_step(frac_rho, rho[i], drho[i]);
    if (dr < lim_rho) lim_rho = dr, tag_rho = tag[i];
    const double dE = palpha::energy_step(frac_e, e[i], tt[type[i]].escale, de[i]);
    if (dE < lim_e) lim_e = dE, tag_e = tag[i];
  }
  double local[NLIMIT + 3] = {palpha::signal_step(cfl, *pi->signal_rate), lim_rho, lim_e,
                              palpha::distension_step(dalpha_max, rate_alpha_max), bad, stats.fail_tag,
                              damage ? damage->local_dt_limit() : big};
  double all[NLIMIT + 3];
  MPI_Allreduce(local, all, NLIMIT + 3, MPI_DOUBLE, MPI_MIN, world);
  lim_damage = all[NLIMIT + 2];

  if (all[NLIMIT] < big) {
    // the owner of the offending atom tells the others what is wrong with it
    int owner = (bad == all[NLIMIT]) ? comm->me : -1, root;
    MPI_Allreduce(&owner, &root, 1, MPI_INT, MPI_MAX, world);
    double info[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    if (comm->me == root) {
      const int i = bad_i;
      const double vmag = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
      const double vals[] = {0.0, rho[i], e[i], x[i][0] + x[i][1] + x[i][2], vmag,
                             alpha ? alpha[i] + alpha_p[i] : 0.0,
                             strength_ ? arr[S_XX + bad_comp][i] : 0.0};
      info[0] = bad_what;
      info[1] = vals[bad_what];
      info[2] = type[i];
      info[3] = bad_comp;
      info[4] = rho[i];
    }
    MPI_Bcast(info, 5, MPI_DOUBLE, root, world);
    const char *names[] = {"", "density rho", "specific energy e", "position", "speed |v|", "distension alpha",
                           "deviatoric stress"};
    const char *comps[] = {"sxx", "syy", "szz", "sxy", "sxz", "syz"};
    const int w = static_cast<int>(info[0]);
    std::string what = names[w], bound = " (must be finite)";
    if (w == palpha::STATE_RHO) bound = " (must be finite and >= 1e-100 kg/m^3)";
    if (w == palpha::STATE_E) bound = fmt::format(" (|e| must be <= c^2 = {:.6g} J/kg: a Newtonian model)", palpha::C_LIGHT2);
    if (w == palpha::STATE_V) bound = fmt::format(" (must be <= c = {:.9g} m/s: a Newtonian model)", palpha::C_LIGHT);
    if (w == palpha::STATE_S) {
      what = fmt::format("deviatoric stress {} (d_palpha_{})", comps[static_cast<int>(info[3])], comps[static_cast<int>(info[3])]);
      bound = fmt::format(" (each component must be finite with |S_ij| <= rho c^2 = {:.6g} Pa)", info[4] * palpha::C_LIGHT2);
    }
    error->all(FLERR,
               "Fix sph/palpha: atom {} (type {}) has an invalid state at step {}: {} = {:.6g}{}. "
               "The run stops here: such a state has no pressure and would spread to its "
               "neighbours (a time step too large for the scene, see cfl/drho/de/adapt, or a state "
               "set by hand)",
               static_cast<bigint>(all[NLIMIT]), static_cast<int>(info[2]), update->ntimestep,
               what, info[1], bound);
  }
  if (all[NLIMIT + 1] < big && !warned) {
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Pair sph/tillotson/palpha: porosity/EOS evaluation failed at step {} (smallest "
                     "atom ID {}); such atoms get a defined state (P = 0) and are counted by compute "
                     "sph/palpha/solver; the total of the run is reported at its end",
                     update->ntimestep, static_cast<bigint>(all[NLIMIT + 1]));
  }
  for (int k = 0; k < NLIMIT; ++k) limit[k] = all[k];

  // the atoms that set the limits (smallest ID on a tie)
  const double sig_tag = *pi->signal_tag;
  double cand[NLIMIT] = {(sig_tag > 0.0 && local[LIM_SIGNAL] == all[LIM_SIGNAL]) ? sig_tag : big,
                         (tag_rho && lim_rho == all[LIM_RHO]) ? static_cast<double>(tag_rho) : big,
                         (tag_e && lim_e == all[LIM_E]) ? static_cast<double>(tag_e) : big,
                         (rate_alpha_tag > 0.0 && local[LIM_ALPHA] == all[LIM_ALPHA]) ? rate_alpha_tag : big};
  double who[NLIMIT];
  MPI_Allreduce(cand, who, NLIMIT, MPI_DOUBLE, MPI_MIN, world);
  for (int k = 0; k < NLIMIT; ++k) limit_tag[k] = (all[k] < big && who[k] < big) ? who[k] : 0.0;
}

namespace {
const char *limit_name(int which)
{
  switch (which) {
    case FixSPHPalpha::BIND_SIGNAL: return "signal (Courant)";
    case FixSPHPalpha::BIND_RHO: return "density change";
    case FixSPHPalpha::BIND_E: return "energy change";
    case FixSPHPalpha::BIND_ALPHA: return "distension change";
    case FixSPHPalpha::BIND_DAMAGE: return "damage growth (fix sph/damage dlimit)";
    case FixSPHPalpha::BIND_DTMAX: return "dtmax";
    default: return "fixed";
  }
}
// how a message names the atom behind a limit
std::string atom_of(double tag)
{
  return tag > 0.0 ? fmt::format("atom {}", static_cast<bigint>(tag)) : std::string("no single atom");
}
// below this fraction of the run's first step, a step is reported as collapsed
constexpr double DT_COLLAPSE = 1.0e-3;
}    // namespace

// the atom that sets a binding limit (0: none known)
double FixSPHPalpha::binding_tag(int which) const
{
  if (which >= BIND_SIGNAL && which <= BIND_ALPHA) return limit_tag[which - BIND_SIGNAL];
  return 0.0;
}

double FixSPHPalpha::compute_dt()
{
  scan_state();
  double dt = palpha::P_HUGE;
  int which = BIND_FIXED;
  for (int k = 0; k < NLIMIT; ++k)
    if (limit[k] < dt) dt = limit[k], which = BIND_SIGNAL + k;
  if (lim_damage < dt) dt = lim_damage, which = BIND_DAMAGE;
  if (dt_max > 0.0 && dt_max <= dt) dt = dt_max, which = BIND_DTMAX;
  if (!adapt) {
    binding = BIND_FIXED;
    // a fixed step above the Courant limit at Courant number 1 (cfl 1) diverges:
    // said once per run, with the atom that sets the limit
    // (at the start of a run at once; during a run counted and said at its end,
    // so that thermo output stays a table)
    const double courant = limit[LIM_SIGNAL] < palpha::P_HUGE ? limit[LIM_SIGNAL] / cfl : palpha::P_HUGE;
    if (update->dt > courant) {
      if (update->setupflag) {
        if (comm->me == 0)
          error->warning(FLERR,
                         "Fix sph/palpha adapt no: the fixed time step {:.6g} exceeds the Courant limit {:.6g} (at "
                         "Courant number 1; {}) at step {}: the integration may be unstable. Use a smaller timestep",
                         update->dt, courant, atom_of(limit_tag[LIM_SIGNAL]), update->ntimestep);
      } else {
        if (over_steps == 0.0) over_first = static_cast<double>(update->ntimestep);
        over_steps += 1.0;
        over_max = std::max(over_max, update->dt / courant);
      }
    }
    return update->dt;
  }
  // a run of 0 steps (evaluation only) takes no step: nothing to limit
  if (which == BIND_FIXED && update->setupflag && update->nsteps == 0) {
    binding = BIND_FIXED;
    return update->dt;
  }
  if (which == BIND_FIXED)
    error->all(FLERR,
               "Fix sph/palpha: no time-step limit at step {}: no atom of the group gives a signal "
               "speed, density or energy change (no atoms left, or all at rest with zero sound "
               "speed); set dtmax, or use adapt no",
               update->ntimestep);
  const std::string who = atom_of(binding_tag(which));
  if (!(dt > 0.0))
    error->all(FLERR, "Fix sph/palpha: time step {:.6g} from the {} limit ({}) at step {} is not positive", dt,
               limit_name(which), who, update->ntimestep);
  if (dt_min > 0.0 && dt < dt_min)
    error->all(FLERR, "Fix sph/palpha: time step {:.6g} fell below dtmin {:.6g} at step {}: the {} limit binds ({})",
               dt, dt_min, update->ntimestep, limit_name(which), who);
  if (dt_first > 0.0 && dt < DT_COLLAPSE * dt_first && !(warned_dt & 1)) {
    warned_dt |= 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix sph/palpha: the time step fell to {:.6g} at step {}, below {:g} of the step {:.6g} the "
                     "fix started with: the {} limit binds ({}). The run will crawl; dtmin stops it instead",
                     dt, update->ntimestep, DT_COLLAPSE, dt_first, limit_name(which), who);
  }
  binding = which;
  return dt;
}

/* ----------------------------------------------------------------------
   global vector: 1 dt of the next step, 2-5 the signal, density, energy and
   alpha limits (0 when absent), 6 which one binds (Binding), 7 the atom ID
   that sets the binding signal, density, energy or alpha limit (0 otherwise), 8 the
   damage-growth limit of fix sph/damage (0 when absent)
------------------------------------------------------------------------- */

double FixSPHPalpha::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n >= 1 && n <= NLIMIT) return limit[n - 1] < palpha::P_HUGE ? limit[n - 1] : 0.0;
  if (n == NLIMIT + 1) return binding;
  if (n == NLIMIT + 3) return lim_damage < palpha::P_HUGE ? lim_damage : 0.0;
  return binding_tag(binding);
}

void FixSPHPalpha::apply_dt(double dt)
{
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

void FixSPHPalpha::reset_dt() {}

/* ----------------------------------------------------------------------
   per-atom bookkeeping
------------------------------------------------------------------------- */

void FixSPHPalpha::grow_arrays(int nmax)
{
  for (int f = 0; f < NFIELD; ++f) {
    if (!active[f]) continue;
    if (custom[f] >= 0)
      arr[f] = memory->grow(atom->dvector[custom[f]], nmax, "atom:dvector");
    else
      memory->grow(arr[f], nmax, "sph/palpha:state");
  }
}

void FixSPHPalpha::copy_arrays(int i, int j, int /*delflag*/)
{
  refresh_custom();
  for (int f = 0; f < NFIELD; ++f)
    if (active[f]) arr[f][j] = arr[f][i];
}

void FixSPHPalpha::set_arrays(int i)
{
  refresh_custom();
  init_atom(i);
  // an atom added during a run (fix deposit, pour) needs its h before the
  // next list build; before a run, setup_pre_exchange() sets it once the masses are final
  if (hvar_ && update->whichflag != 0) set_h(i, true);
}

int FixSPHPalpha::pack_exchange(int i, double *buf)
{
  refresh_custom();
  int m = 0;
  for (int f = 0; f < NFIELD; ++f)
    if (active[f] && specs[f].persistent) buf[m++] = arr[f][i];
  return m;
}

int FixSPHPalpha::unpack_exchange(int nlocal, double *buf)
{
  refresh_custom();
  int m = 0;
  for (int f = 0; f < NFIELD; ++f) {
    if (!active[f]) continue;
    arr[f][nlocal] = specs[f].persistent ? buf[m++] : 0.0;
  }
  return m;
}

int FixSPHPalpha::pack_restart(int i, double *buf)
{
  refresh_custom();
  int m = 3;
  for (int f = 0; f < NFIELD; ++f)
    if (active[f] && specs[f].persistent) {
      buf[m++] = f;
      buf[m++] = arr[f][i];
    }
  buf[0] = m;
  buf[1] = -RESTART_VERSION;
  buf[2] = (m - 3) / 2;
  return m;
}

void FixSPHPalpha::unpack_restart(int nlocal, int nth)
{
  refresh_custom();
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  const double *rec = extra[nlocal] + m;
  const int size = static_cast<int>(rec[0]);
  if (static_cast<int>(rec[1]) != -RESTART_VERSION)
    error->one(FLERR, "Fix sph/palpha: per-atom restart record of atom {} has version {} (this plugin reads {})",
               atom->tag[nlocal], -static_cast<int>(rec[1]), RESTART_VERSION);
  const int n = static_cast<int>(rec[2]);
  if (size != 3 + 2 * n)
    error->one(FLERR, "Fix sph/palpha: per-atom restart record of atom {} is truncated", atom->tag[nlocal]);
  init_atom(nlocal);
  int restored = 0;
  bool drop_s = false, drop_a = false;
  for (int k = 0; k < n; ++k) {
    const int f = static_cast<int>(rec[3 + 2 * k]);
    if (f < 0 || f >= NFIELD)
      error->one(FLERR, "Fix sph/palpha: per-atom restart record of atom {} names unknown field {}",
                 atom->tag[nlocal], f);
    if (!active[f] || !specs[f].persistent) {    // written by another closure layout or with strength
      const double val = rec[4 + 2 * k];
      if (((f >= S_XX && f <= S_YZ) || f == EPS_P) && val != 0.0) drop_s = true;
      if ((f == ALPHA || f == ALPHA_P) && val > 1.0) drop_a = true;
      continue;
    }
    arr[f][nlocal] = rec[4 + 2 * k];
    ++restored;
  }
  // derivatives of another layout's run are not this run's: start afresh
  if (restored != npersist) arr[VALID][nlocal] = 0.0;
  dropped[0] += drop_s ? 1.0 : 0.0;
  dropped[1] += drop_a ? 1.0 : 0.0;
}

int FixSPHPalpha::size_restart(int /*i*/)
{
  return 3 + 2 * npersist;
}

int FixSPHPalpha::maxsize_restart()
{
  return 3 + 2 * npersist;
}

double FixSPHPalpha::memory_usage()
{
  int n = 0;
  for (int f = 0; f < NFIELD; ++f) n += active[f];
  return static_cast<double>(n) * atom->nmax * sizeof(double);
}
