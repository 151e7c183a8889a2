// The elastic verification of issue 3 on one calibrated packing: uniform tension (E, nu), pure
// shear (G against E / (2 (1 + nu))), and explicit dynamic relaxation against the implicit solve.
#pragma once
#include <nlohmann/json.hpp>

#include "tbc/core/packing.hpp"
#include "tbc/solver/calibration.hpp"

namespace tbc {

struct ElasticCheckOptions {
  double E = 183e9, nu = 0.25;       ///< targets (plane stress)
  double explicit_tolerance = 1e-8;  ///< relative residual of the explicit relaxation
  bool run_explicit = true;
};

/// Returns E_rel_error, nu_abs_error, shear_modulus_rel_error, explicit_implicit_rel_diff and the
/// figures behind them (measured E, nu, G, steps, seconds).
nlohmann::json elastic_check(const Packing& packing, const Calibration& cal, const ElasticCheckOptions& opt);

}  // namespace tbc
