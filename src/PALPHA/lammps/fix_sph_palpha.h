/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU).

   fix sph/palpha: owns the per-atom SPH state (rho, e, and for porous
   scenes alpha and alpha_p), integrates x, v, rho, e (and alpha for the
   rate closure) with a predictor-corrector that keeps runs split by `run`
   or by restart files on the same trajectory, and sets the adaptive time
   step. Doc: doc/lammps/fix_sph_palpha.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/palpha,FixSPHPalpha);
// clang-format on
#else

#ifndef LMP_FIX_SPH_PALPHA_H
#define LMP_FIX_SPH_PALPHA_H

#include "fix.h"

#include "palpha_glue.h"
#include "physics/particle_eos_kernel.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSPHPalpha : public Fix {
 public:
  // Field registry. The ids are written into restart records: never
  // renumber, only append. Which fields exist depends on the layout of the
  // pair's closure (field_spec()); a scene without porosity allocates none
  // of the distension fields.
  enum Field {
    RHO,        // bulk density            (d_palpha_rho)
    ENERGY,     // specific internal energy (d_palpha_e)
    DRHO_C,     // committed drho/dt of the last step
    DE_C,       // committed de/dt
    AX,         // committed acceleration (f/m after all fixes)
    AY,
    AZ,
    VALID,      // 1 once the committed derivatives exist
    PRESS,      // pressure of the last evaluation
    SOUND,      // sound speed
    DRHO,       // accumulators of the force evaluation (ghosts too)
    DE,
    ALPHA,      // distension of the last evaluation (d_palpha_alpha)
    ALPHA_P,    // plastic distension               (d_palpha_alpha_p)
    RHO_S,      // implicit: matrix density of the last solve (Newton start)
    DALPHA,     // rate: dalpha/dt of the last step
    RHO_N,      // rate: rho, e at the start of the step (migrate with the atom
    E_N,        //    between the predictor and the corrector)
    ALPHA_T,    // implicit: trial alpha, alpha_p, rho_s of the evaluation
    ALPHA_P_T,
    RHO_S_T,
    ITER,       // solver iterations, |F|, flags (1 bisection, 2 not converged)
    RESID,
    FLAGS,
    S_XX,       // strength: deviatoric stress (d_palpha_sxx ...), xx yy zz xy xz yz
    S_YY,
    S_ZZ,
    S_XY,
    S_XZ,
    S_YZ,
    DSC_XX,     // strength: committed dS/dt of the last step
    DSC_YY,
    DSC_ZZ,
    DSC_XY,
    DSC_XZ,
    DSC_YZ,
    DS_XX,      // strength: dS/dt of the evaluation
    DS_YY,
    DS_ZZ,
    DS_XY,
    DS_XZ,
    DS_YZ,
    A_XX,       // retired, never allocated: the velocity-gradient sums are scratch of the pair
                //   (one contiguous block of 9 per atom); the ids stay reserved so that the
                //   field ids of restart records keep their meaning
    A_XY,
    A_XZ,
    A_YX,
    A_YY,
    A_YZ,
    A_ZX,
    A_ZY,
    A_ZZ,
    EPS_P,      // strength: accumulated von Mises plastic strain
    YIELDED,    // strength: 1 if the radial return acted in the last step
    H,          // h variable: smoothing length of the last force evaluation (d_palpha_h)
    HK,         // h variable: K = h rho^(1/d), fixed per atom (smoothing_length_kernel.h); 0: not yet set
    XB,         // h variable: position and h at the last neighbour-list build
    YB,
    ZB,
    HB,
    NFIELD
  };
  // How a field lives: persistent fields migrate and are written to restart
  // files; ghost fields are sent to ghost atoms before the pair loop
  // (forward) or summed back from them after it (reverse).
  enum Ghost { GHOST_NONE = 0, GHOST_FORWARD = 1, GHOST_REVERSE = 2 };
  struct FieldSpec {
    const char *name;      // for messages and the docs
    const char *custom;    // name of the atom custom vector users may read/set, or nullptr
    int layouts;           // bit mask of the layouts that use it (1 << palpha_glue::Layout)
    int persistent;
    int ghost;             // Ghost
    int needs;             // Need: exists only when the pair has strength / per-atom h (0: always)
  };
  enum Need { NEED_STRENGTH = 1, NEED_VARH = 2 };
  static const FieldSpec &field_spec(int f);

  FixSPHPalpha(class LAMMPS *, int, char **);
  ~FixSPHPalpha() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void post_integrate() override;
  void setup_pre_exchange() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void post_run() override;
  void reset_dt() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // state access for the pair style and the computes
  bool has(int f) const { return active[f] != 0; }
  double *field(int f) const { return arr[f]; }
  int layout() const { return layout_; }
  int strength() const { return strength_; }
  int h_variable() const { return hvar_; }
  // h variable: the ghosts' h brought up to date from their owners, for a
  // style that reads h outside the pair's force evaluation (a compute at
  // output or between runs); an error if h is not set yet (before the first run)
  void forward_h(const char *who);
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  // fields sent to ghosts before the pair loop / summed back after it, in a fixed order
  const std::vector<int> &forward_fields() const { return forward; }
  const std::vector<int> &reverse_fields() const { return reverse; }

  // solver health: the last force evaluation on this rank, and totals
  void record_evaluation(const palpha::SolveStats &s);
  const palpha::SolveStats &evaluation_stats() const { return stats; }
  double total_solves() const { return total_solve; }
  double total_failures() const { return total_fail; }

  // time-step limits of the last scan (global vector of the fix, doc page)
  enum Limit { LIM_SIGNAL = 0, LIM_RHO, LIM_E, LIM_ALPHA, NLIMIT };
  enum Binding { BIND_FIXED = 0, BIND_SIGNAL, BIND_RHO, BIND_E, BIND_ALPHA, BIND_DTMAX, BIND_DAMAGE };

 private:
  int layout_;
  int strength_;
  int hvar_;                       // per-atom h (pair keyword h variable)
  double box_build[9];             // boxlo, boxhi, xy xz yz at the last neighbour-list build
  int active[NFIELD];
  int custom[NFIELD];    // index of the atom custom vector, -1 if private
  double *arr[NFIELD];
  int npersist;
  std::vector<int> forward, reverse;

  // time step control
  int adapt;
  double cfl, frac_rho, frac_e, dalpha_max, dt_max, dt_min;
  double rate_alpha_max;           // max |d alpha|/dt of the last step (local)
  double rate_alpha_tag;           // the atom that has it (local; 0: none)
  double dt_first;                 // the step of the fix's first run (for the collapse warning)
  int warned_dt;                   // bits: 1 step collapse, 4 h at h_min (said once per run)
  double over_steps, over_max, over_first;    // adapt no: steps above the Courant limit in this run
  double dropped[2];               // restart: atoms whose stress / distension the current pair drops
  double damaged_seen;             // atoms with D > 0 at the end of the last run while fix sph/damage acted
  double limit[NLIMIT];            // global time-step limits of the last scan (P_HUGE: none)
  double limit_tag[NLIMIT];        // atom that sets each limit (0: none)
  double lim_damage;               // fix sph/damage's limit on the growth of D^(1/3) per step (P_HUGE: none)
  int binding;                     // which limit set the step (Binding)

  // solver health
  palpha::SolveStats stats;        // last evaluation, this rank
  double total_solve, total_fail;  // since the fix was defined, this rank
  double run_fail;                 // failures in the current run, this rank
  int warned;                      // the first failure of this run was reported

  const palpha_glue::PairInfo *pinfo;    // the pair's tables, cached for pair_seen
  class FixSPHDamage *damage;            // fix sph/damage or nullptr (found in init)
  class Pair *pair_seen;
  std::string pair_style_seen;
  const palpha_glue::PairInfo *info();
  void refresh_custom();
  void init_atom(int i);
  void set_h(int i, bool fresh);
  void scan_state();
  void refuse_fixed_step_fixes();
  void report_dropped_state();
  double compute_dt();
  double binding_tag(int which) const;
  void apply_dt(double);
};

}    // namespace LAMMPS_NS

#endif
#endif
