/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only
   SPDX-FileCopyrightText: 2026 lammps-palpha developers
   lammps-palpha: LAMMPS styles (CPU), typed keyword values.

   One parser for the typed values of every keyword of the package's
   styles. LAMMPS' utils::logical / numeric / inumeric stop with a generic
   "Expected ... parameter instead of ..." that names neither the style nor
   the keyword; these name both, and the values allowed, the same way as the
   styles' range errors do. Numbers must be finite (nan and inf are not
   numbers to utils:: either; the message says so), and a runaway token is
   clipped before it is echoed.
------------------------------------------------------------------------- */

#ifndef LMP_PALPHA_ARGS_H
#define LMP_PALPHA_ARGS_H

#include "error.h"
#include "lammps.h"
#include "lmptype.h"
#include "utils.h"

#include "host/material_io.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace palpha_args {

// `who` starts the message: "Pair style sph/tillotson/palpha", "Fix sph/damage", ...
inline bool logical(const char *file, int line, LAMMPS *lmp, const std::string &who, const std::string &key,
                    const char *val)
{
  const std::string v = val;
  if (v == "yes" || v == "on" || v == "true" || v == "1") return true;
  if (v == "no" || v == "off" || v == "false" || v == "0") return false;
  lmp->error->all(file, line, "{} keyword {}: expected yes or no, got '{}'", who, key, palpha::io::clip(v));
}

inline double number(const char *file, int line, LAMMPS *lmp, const std::string &who, const std::string &key,
                     const char *val)
{
  const std::string v = val;
  if (v.size() > 64 || !utils::is_double(v))
    lmp->error->all(file, line, "{} keyword {}: expected a number, got '{}'", who, key, palpha::io::clip(v));
  const double d = utils::numeric(file, line, v, false, lmp);
  if (!std::isfinite(d))
    lmp->error->all(file, line, "{} keyword {}: expected a finite number, got '{}'", who, key, palpha::io::clip(v));
  return d;
}

inline bigint big_integer(const char *file, int line, LAMMPS *lmp, const std::string &who, const std::string &key,
                          const char *val)
{
  const std::string v = val;
  if (v.size() > 20 || !utils::is_integer(v))
    lmp->error->all(file, line, "{} keyword {}: expected an integer, got '{}'", who, key, palpha::io::clip(v));
  return utils::bnumeric(file, line, v, false, lmp);
}

inline int integer(const char *file, int line, LAMMPS *lmp, const std::string &who, const std::string &key,
                   const char *val)
{
  const bigint b = big_integer(file, line, lmp, who, key, val);
  if (b < -2147483647LL || b > 2147483647LL)
    lmp->error->all(file, line, "{} keyword {}: integer {} is out of range", who, key, val);
  return static_cast<int>(b);
}

}    // namespace palpha_args
}    // namespace LAMMPS_NS

#endif
