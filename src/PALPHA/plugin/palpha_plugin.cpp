/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: plugin layer. Registers the styles with `plugin load`
   (or LAMMPS_PLUGIN_PATH auto-loading) after checking that the running
   LAMMPS is the version the plugin was compiled against: class layouts
   differ between LAMMPS versions, so a mismatch would crash later.
------------------------------------------------------------------------- */

#if defined(PALPHA_OWN_PLUGIN_ABI)
#include "lammpsplugin_abi.h"
#else
#include "lammpsplugin.h"
#endif

#include "library.h"
#include "version.h"

#include "compute_sph_fragments.h"
#include "compute_sph_palpha_atom.h"
#include "compute_sph_palpha_solver.h"
#include "fix_sph_damage.h"
#include "fix_sph_palpha.h"
#include "pair_sph_tillotson_palpha.h"

#include <cstdio>
#include <string>

#ifndef PALPHA_LAMMPS_VERSION_NUM
#error "PALPHA_LAMMPS_VERSION_NUM (e.g. 20250722) must be defined by the build"
#endif
#ifndef PALPHA_VERSION
#define PALPHA_VERSION "unknown"
#endif

using namespace LAMMPS_NS;

namespace {
void *pair_creator(void *lmp)
{
  return new PairSPHTillotsonPalpha(static_cast<LAMMPS *>(lmp));
}
void *fix_creator(void *lmp, int narg, char **arg)
{
  return new FixSPHPalpha(static_cast<LAMMPS *>(lmp), narg, arg);
}
void *damage_creator(void *lmp, int narg, char **arg)
{
  return new FixSPHDamage(static_cast<LAMMPS *>(lmp), narg, arg);
}
void *compute_atom_creator(void *lmp, int narg, char **arg)
{
  return new ComputeSPHPalphaAtom(static_cast<LAMMPS *>(lmp), narg, arg);
}
void *compute_fragments_creator(void *lmp, int narg, char **arg)
{
  return new ComputeSPHFragments(static_cast<LAMMPS *>(lmp), narg, arg);
}
void *compute_solver_creator(void *lmp, int narg, char **arg)
{
  return new ComputeSPHPalphaSolver(static_cast<LAMMPS *>(lmp), narg, arg);
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  // the C library call does not depend on the LAMMPS class layout
  const int running = lammps_version(lmp);
  if (running != PALPHA_LAMMPS_VERSION_NUM) {
    const std::string msg = "lammps-palpha plugin " PALPHA_VERSION " was built for LAMMPS version " +
        std::to_string(PALPHA_LAMMPS_VERSION_NUM) + " but this is LAMMPS " + std::to_string(running) +
        ": its styles are NOT registered (rebuild the plugin against this LAMMPS)";
    fprintf(stderr, "ERROR: %s\n", msg.c_str());
    lammps_error(lmp, LMP_ERROR_WARNING, msg.c_str());
    return;
  }
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t p;
  p.version = LAMMPS_VERSION;
  p.author = "lammps-palpha developers";
  p.handle = handle;

  p.style = "pair";
  p.name = "sph/tillotson/palpha";
  p.info = "SPH with Tillotson EOS and P-alpha porosity (lammps-palpha " PALPHA_VERSION ")";
  p.creator.v1 = (lammpsplugin_factory1 *) &pair_creator;
  (*reg)(&p, lmp);

  p.style = "fix";
  p.name = "sph/palpha";
  p.info = "SPH state and time integration for sph/tillotson/palpha";
  p.creator.v2 = (lammpsplugin_factory2 *) &fix_creator;
  (*reg)(&p, lmp);

  p.name = "sph/damage";
  p.info = "Grady-Kipp tensile and porous damage for sph/tillotson/palpha";
  p.creator.v2 = (lammpsplugin_factory2 *) &damage_creator;
  (*reg)(&p, lmp);

  p.style = "compute";
  p.name = "sph/palpha/atom";
  p.info = "per-atom SPH/P-alpha state";
  p.creator.v2 = (lammpsplugin_factory2 *) &compute_atom_creator;
  (*reg)(&p, lmp);

  p.name = "sph/palpha/solver";
  p.info = "global porosity solver health";
  p.creator.v2 = (lammpsplugin_factory2 *) &compute_solver_creator;
  (*reg)(&p, lmp);

  p.name = "sph/fragments";
  p.info = "fragments of damaged bodies: ids, largest fragments, catalogue";
  p.creator.v2 = (lammpsplugin_factory2 *) &compute_fragments_creator;
  (*reg)(&p, lmp);
}
