/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU).

   compute sph/fragments (doc/lammps/compute_sph_fragments.rst).
   1. Intact atoms (D < threshold) start with their own ID; each takes the
      smallest ID among its intact neighbours closer than link * h_ij,
      locally until nothing changes, then the ghosts are refreshed; until no
      rank changes anything. The result, the smallest ID of each connected
      set, does not depend on the decomposition.
   2. A damaged atom links nothing but joins the fragment of its nearest
      intact neighbour within the link distance (the smaller ID on a tie),
      else it is a fragment of its own: every atom of the group belongs to
      exactly one fragment, so the fragment masses add up to the group's.
   3. Per fragment: atoms, mass, centre of mass (unwrapped coordinates) and
      velocity, summed per rank and merged on rank 0; a fragment whose
      smallest ID is a joined damaged atom is relabelled to it, so the id
      is the smallest atom ID of the fragment.
------------------------------------------------------------------------- */

#include "compute_sph_fragments.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sph_damage.h"
#include "fix_sph_palpha.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "palpha_args.h"
#include "update.h"
#include "utils.h"

#include "host/material_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <mpi.h>

using namespace LAMMPS_NS;

ComputeSPHFragments::ComputeSPHFragments(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), dthresh(1.0), lfac(1.0), nmax(0), fid(nullptr), dmg(nullptr), comm_src(nullptr),
    table(nullptr), ntable(0), summary{0, 0, 0, 0, 0}, found_step(-1), list(nullptr), damage(nullptr), hatom(nullptr),
    pinfo(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, std::string("compute sph/fragments ") + arg[iarg], error);
    const bool known = strcmp(arg[iarg], "damage") == 0 || strcmp(arg[iarg], "link") == 0;
    const double v = known ? palpha_args::number(FLERR, lmp, "Compute sph/fragments", arg[iarg], arg[iarg + 1]) : 0.0;
    if (strcmp(arg[iarg], "damage") == 0) {
      if (!(v > 0.0 && v <= 1.0))
        error->all(FLERR, "Compute sph/fragments keyword damage must be in (0, 1], got {}", arg[iarg + 1]);
      dthresh = v;
    } else if (strcmp(arg[iarg], "link") == 0) {
      if (!(v > 0.0 && v <= 2.0))
        error->all(FLERR,
                   "Compute sph/fragments keyword link must be in (0, 2] (units of h; the neighbour list "
                   "reaches 2 h), got {}",
                   arg[iarg + 1]);
      lfac = v;
    } else {
      error->all(FLERR, "Unknown compute sph/fragments keyword: {} (allowed: damage, link)",
                 palpha::io::clip(arg[iarg]));
    }
    iarg += 2;
  }
  peratom_flag = 1;
  size_peratom_cols = 0;
  vector_flag = 1;
  size_vector = 5;
  extvector = 0;
  local_flag = 1;
  size_local_cols = NCOL;
  size_local_rows = 0;
  comm_forward = 1;
  vector = summary;
}

ComputeSPHFragments::~ComputeSPHFragments()
{
  memory->destroy(fid);
  memory->destroy(dmg);
  memory->destroy(table);
}

void ComputeSPHFragments::init()
{
  Pair *p = force->pair_match(palpha_glue::PAIR_STYLE, 0);
  int dim = 0;
  pinfo = p ? static_cast<const palpha_glue::PairInfo *>(p->extract(palpha_glue::PAIR_INFO, dim)) : nullptr;
  if (!pinfo || !pinfo->have_materials)
    error->all(FLERR, "Compute sph/fragments requires pair_style sph/tillotson/palpha with its materials");
  auto dfixes = modify->get_fix_by_style(palpha_glue::DAMAGE_STYLE);
  damage = dfixes.empty() ? nullptr : dynamic_cast<FixSPHDamage *>(dfixes.front());
  // with per-atom h a size list (radius = h) holds every pair within h_i + h_j >= link h_ij
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL |
                            (pinfo->h_var ? NeighConst::REQ_SIZE : 0));
  found_step = -1;
}

void ComputeSPHFragments::setup()
{
  found_step = -1;
}

void ComputeSPHFragments::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

int ComputeSPHFragments::pack_forward_comm(int n, int *lst, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  for (int k = 0; k < n; ++k) buf[k] = comm_src[lst[k]];
  return n;
}

void ComputeSPHFragments::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; ++k) comm_src[first + k] = buf[k];
}

/* ----------------------------------------------------------------------
   the search (once per step, whichever output asks first)
------------------------------------------------------------------------- */

void ComputeSPHFragments::find()
{
  // one search per step of a run (every output of the step sees the same
  // atoms); between runs (write_dump, or after set, displace_atoms, ...) and
  // after a run's setup (which may sort and migrate atoms) always a new one
  if (update->whichflag != 0 && found_step == update->ntimestep) return;
  found_step = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(fid);
    memory->destroy(dmg);
    memory->create(fid, nmax, "sph/fragments:fid");
    memory->create(dmg, nmax, "sph/fragments:dmg");
    vector_atom = fid;
  }
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  // the state of this step reaches the ghosts: positions, h, damage, group (as the id 0)
  comm->forward_comm();
  hatom = nullptr;
  if (pinfo->h_var) {
    auto sfixes = modify->get_fix_by_style(palpha_glue::FIX_STYLE);
    if (sfixes.empty()) error->all(FLERR, "Compute sph/fragments with h variable requires fix sph/palpha");
    auto *state = static_cast<FixSPHPalpha *>(sfixes.front());
    state->forward_h("Compute sph/fragments");
    hatom = state->field(FixSPHPalpha::H);
  }
  const double *dact = damage ? damage->acting() : nullptr;
  for (int i = 0; i < nlocal; ++i) dmg[i] = dact ? dact[i] : 0.0;
  comm_src = dmg;
  comm->forward_comm(this);
  for (int i = 0; i < nlocal; ++i) fid[i] = (mask[i] & groupbit) ? static_cast<double>(tag[i]) : 0.0;
  comm_src = fid;
  comm->forward_comm(this);
  neighbor->build_one(list);

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  auto linked = [&](int i, int j, double &r2out) {
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double lk = lfac * palpha_glue::pair_h(*pinfo, hatom, type[i], type[j], i, j);
    r2out = r2;
    return r2 < lk * lk;
  };
  auto intact = [&](int k) { return fid[k] > 0.0 && dmg[k] < dthresh; };

  // 1. smallest ID over intact neighbours, to a fixed point
  int anychange = 1;
  while (anychange) {
    int change = 0;
    bool again = true;
    while (again) {
      again = false;
      for (int ii = 0; ii < inum; ++ii) {
        const int i = ilist[ii];
        if (!intact(i)) continue;
        double best = fid[i];
        for (int jj = 0; jj < numneigh[i]; ++jj) {
          const int j = firstneigh[i][jj] & NEIGHMASK;
          double r2;
          if (intact(j) && fid[j] < best && linked(i, j, r2)) best = fid[j];
        }
        if (best < fid[i]) fid[i] = best, again = true, change = 1;
      }
    }
    comm->forward_comm(this);
    MPI_Allreduce(&change, &anychange, 1, MPI_INT, MPI_MAX, world);
  }

  // 2. damaged atoms join their nearest intact neighbour's fragment
  std::vector<double> joined(nlocal, 0.0);
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    if (i >= nlocal || !(mask[i] & groupbit) || intact(i)) continue;
    double best_r2 = -1.0, best_id = static_cast<double>(tag[i]);
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int j = firstneigh[i][jj] & NEIGHMASK;
      double r2;
      if (!intact(j) || !linked(i, j, r2)) continue;
      if (best_r2 < 0.0 || r2 < best_r2 || (r2 == best_r2 && fid[j] < best_id)) best_r2 = r2, best_id = fid[j];
    }
    joined[i] = best_id;
  }
  for (int i = 0; i < nlocal; ++i)
    if ((mask[i] & groupbit) && !intact(i)) fid[i] = joined[i] > 0.0 ? joined[i] : static_cast<double>(tag[i]);

  // 3. the catalogue: per-rank sums by fragment, merged on rank 0. Record:
  //    the NCOL columns, the smallest ID, then the atoms per type. With
  //    per-type masses the mass is sum_t n_t m_t, the same whatever the order
  //    of the partial sums (so equal fragments tie exactly, and the order of
  //    the table does not depend on the ranks); with per-atom masses (rmass)
  //    it is the sum of the atoms' masses.
  const int ntypes = atom->ntypes;
  const int NREC = NCOL + 1 + ntypes;
  const double *rmass = atom->rmass, *mass = atom->mass;
  double **v = atom->v;
  const imageint *image = atom->image;
  std::map<double, std::vector<double>> loc;    // by search id
  auto record = [&](std::map<double, std::vector<double>> &mp, double key) -> std::vector<double> & {
    auto it = mp.find(key);
    if (it == mp.end()) {
      std::vector<double> r(NREC, 0.0);
      r[C_ID] = key;
      r[NCOL] = key;
      it = mp.emplace(key, r).first;
    }
    return it->second;
  };
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    std::vector<double> &r = record(loc, fid[i]);
    r[C_COUNT] += 1.0;
    r[C_MASS] += m;
    for (int d = 0; d < 3; ++d) {
      r[C_X + d] += m * xu[d];
      r[C_VX + d] += m * v[i][d];
    }
    r[NCOL] = std::min(r[NCOL], static_cast<double>(tag[i]));    // smallest ID, joined atoms included
    r[NCOL + type[i]] += 1.0;
  }
  std::vector<double> send;
  send.reserve(loc.size() * NREC);
  for (const auto &kv : loc) send.insert(send.end(), kv.second.begin(), kv.second.end());
  const int nsend = static_cast<int>(send.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Gather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> recv;
  if (comm->me == 0) {
    for (int p = 1; p < comm->nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
    recv.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(send.data(), nsend, MPI_DOUBLE, recv.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, world);
  double sum5[5] = {0, 0, 0, 0, 0};
  std::vector<double> relabel;    // (search id, fragment id) pairs that differ
  ntable = 0;
  if (comm->me == 0) {
    std::map<double, std::vector<double>> all;
    for (size_t k = 0; k + NREC <= recv.size(); k += NREC) {
      std::vector<double> &r = record(all, recv[k]);
      for (int c = 1; c < NCOL; ++c) r[c] += recv[k + c];
      r[NCOL] = std::min(r[NCOL], recv[k + NCOL]);
      for (int t = 1; t <= ntypes; ++t) r[NCOL + t] += recv[k + NCOL + t];
    }
    std::vector<std::array<double, NCOL>> rows;
    double total = 0.0;
    for (auto &kv : all) {
      const std::vector<double> &q = kv.second;
      std::array<double, NCOL> r;
      for (int c = 0; c < NCOL; ++c) r[c] = q[c];
      if (!rmass) {
        double mt = 0.0;
        for (int t = 1; t <= ntypes; ++t) mt += q[NCOL + t] * mass[t];
        r[C_MASS] = mt;
      }
      for (int d = 0; d < 3; ++d) {
        r[C_X + d] /= q[C_MASS];
        r[C_VX + d] /= q[C_MASS];
      }
      if (q[NCOL] < r[C_ID]) {    // a joined damaged atom has the smallest ID
        relabel.push_back(r[C_ID]);
        relabel.push_back(q[NCOL]);
        r[C_ID] = q[NCOL];
      }
      total += r[C_MASS];
      rows.push_back(r);
    }
    // heaviest first, the smaller ID on a tie
    std::sort(rows.begin(), rows.end(), [](const std::array<double, NCOL> &a, const std::array<double, NCOL> &b) {
      return a[C_MASS] != b[C_MASS] ? a[C_MASS] > b[C_MASS] : a[C_ID] < b[C_ID];
    });
    ntable = static_cast<int>(rows.size());
    memory->destroy(table);
    memory->create(table, std::max(ntable, 1), NCOL, "sph/fragments:table");
    for (int k = 0; k < ntable; ++k)
      for (int c = 0; c < NCOL; ++c) table[k][c] = rows[k][c];
    sum5[0] = ntable;
    sum5[1] = ntable > 0 ? rows[0][C_MASS] : 0.0;
    sum5[2] = (ntable > 0 && total > 0.0) ? rows[0][C_MASS] / total : 0.0;
    sum5[3] = ntable > 1 ? rows[1][C_MASS] : 0.0;
    sum5[4] = (ntable > 1 && total > 0.0) ? rows[1][C_MASS] / total : 0.0;
  }
  MPI_Bcast(sum5, 5, MPI_DOUBLE, 0, world);
  int nrel = static_cast<int>(relabel.size());
  MPI_Bcast(&nrel, 1, MPI_INT, 0, world);
  if (nrel > 0) {
    relabel.resize(nrel);
    MPI_Bcast(relabel.data(), nrel, MPI_DOUBLE, 0, world);
    std::map<double, double> to;
    for (int k = 0; k + 1 < nrel; k += 2) to[relabel[k]] = relabel[k + 1];
    for (int i = 0; i < nlocal; ++i) {
      auto it = to.find(fid[i]);
      if (it != to.end()) fid[i] = it->second;
    }
  }
  for (int k = 0; k < 5; ++k) summary[k] = sum5[k];
}

void ComputeSPHFragments::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  find();
}

void ComputeSPHFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  find();
  vector = summary;
}

void ComputeSPHFragments::compute_local()
{
  invoked_local = update->ntimestep;
  find();
  size_local_rows = comm->me == 0 ? ntable : 0;
  array_local = table;
}

double ComputeSPHFragments::memory_usage()
{
  return 2.0 * nmax * sizeof(double) + static_cast<double>(ntable) * NCOL * sizeof(double);
}
