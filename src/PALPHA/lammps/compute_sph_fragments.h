/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU).

   compute sph/fragments: fragments of damaged bodies (friends of friends
   through undamaged neighbours, across MPI ranks), a fragment id per atom
   (the smallest atom ID of the fragment), the largest fragments and a
   per-fragment catalogue. Doc: doc/lammps/compute_sph_fragments.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/fragments,ComputeSPHFragments);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPH_FRAGMENTS_H
#define LMP_COMPUTE_SPH_FRAGMENTS_H

#include "compute.h"

#include "palpha_glue.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPHFragments : public Compute {
 public:
  ComputeSPHFragments(class LAMMPS *, int, char **);
  ~ComputeSPHFragments() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup() override;
  void compute_peratom() override;
  void compute_vector() override;
  void compute_local() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // columns of the per-fragment table (local array, rows on rank 0)
  enum Column { C_ID = 0, C_COUNT, C_MASS, C_X, C_Y, C_Z, C_VX, C_VY, C_VZ, NCOL };

 private:
  double dthresh;    // keyword damage: atoms with D >= dthresh do not link
  double lfac;       // keyword link: link distance in units of h_ij
  int nmax;
  double *fid;       // fragment id per atom (owned and ghost)
  double *dmg;       // damage per atom (owned and ghost)
  double *comm_src;  // what pack_forward_comm sends
  double **table;    // the catalogue (rank 0)
  int ntable;
  double summary[5];
  bigint found_step;    // step of the last search (-1: none)
  class NeighList *list;
  class FixSPHDamage *damage;
  const double *hatom;    // fix sph/palpha's per-atom h (owned and ghost) under h variable, else nullptr
  const palpha_glue::PairInfo *pinfo;

  void find();
};

}    // namespace LAMMPS_NS

#endif
#endif
