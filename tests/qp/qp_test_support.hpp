#pragma once

#include <gtest/gtest.h>

#include "qp/active_set_solver.hpp"
#include "qp/kkt.hpp"

namespace limbmpc::qp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kKktTolerance = 1e-8;

// Asserts status optimal and the KKT conditions to kKktTolerance.
inline ::testing::AssertionResult satisfies_kkt(const Problem& p, const Result& r) {
  if (r.status != Status::optimal)
    return ::testing::AssertionFailure() << "status " << to_string(r.status);
  const KktResiduals k = kkt_residuals(p, r);
  if (k.worst() > kKktTolerance)
    return ::testing::AssertionFailure()
           << "KKT residuals: stationarity " << k.stationarity << ", primal " << k.primal
           << ", dual " << k.dual << ", complementarity " << k.complementarity;
  return ::testing::AssertionSuccess();
}

}  // namespace limbmpc::qp
