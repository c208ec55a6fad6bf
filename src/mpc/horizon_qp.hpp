// The N-step MPC's condensed quadratic program over the paper's quasistatic
// model: the Fig. 2 QP (mpc/fig2_qp.hpp) written for N stages, with the
// change of the equilibrium positions at every stage as the unknowns,
// u = (u_0, ..., u_{N-1}), u_k = Delta x_eq at stage k (N nd unknowns).
//
// Stage k's move is predicted with the linearisation (Q_k = dq/dx_eq,
// F_k = df/dx_eq) of stage k: all taken at the measured state, or each at
// the pose the plan predicts for it (re-linearised along the path), so that
//   q_{k+1} = q + sum_{j<=k} Q_j u_j,   f_{k+1} = f + sum_{j<=k} F_j u_j.
// Condensed: these are substituted, so the QP has only the u's.
//
//   minimise  sum_k  alpha ||T_k - q_{k+1}||^2                 (Eq. 7 per stage)
//                  + beta sum_i ||f_{k+1,i}||^2                (Eq. 8)
//                  + gamma sum_i<j (n_i'f_{k+1,i} - n_j'f_{k+1,j})^2   (Eq. 9)
//                  + delta ||F_k u_k||^2                       (force change, delta = force_change)
//   subject to, at every stage k,
//     joint limits on q_{k+1}                                   (Eq. 10)
//     |u_k| <= step (bounds)                                    (Eq. 11)
//     the friction cone and the normal-force band on f_{k+1}    (Eqs. 12-13)
//
// T_k are the waypoints ahead (T_0 the active one). Normals and tangents
// of stage k are those at its linearisation pose. With N = 1 and delta = 0
// this is exactly the Fig. 2 QP (same rows, same order; a test).
//
// The cost is assembled as 1/2 u'Hu + g'u with H = 2 S'WS, g = 2 S'Wc from
// the stacked stage residuals r = c + S u (W their weights): one product
// instead of N^2 block sums. Nothing allocates once the workspace is sized.
#pragma once

#include <span>

#include "mpc/fig2_qp.hpp"

namespace limbmpc::mpc {

// One stage's model: its linearisation and the pose it was taken at.
struct HorizonStage {
  limb::Linearisation lin;
  limb::ContactVector normals, tangents;  // at the stage's linearisation pose
};

// Rows of the condensed QP: `per_stage` rows per stage in Fig. 2's order
// (joint limits, friction cone, normal band), stage after stage.
struct HorizonLayout {
  int stages = 0;
  RowLayout stage;  // of stage 0; stage k's rows are offset by k * per_stage()
  int per_stage() const { return stage.rows(); }
  int rows() const { return stages * per_stage(); }
};

struct HorizonWorkspace {
  Eigen::MatrixXd S, WS, cum_q, cum_f;
  Eigen::VectorXd c, w;
};

// Fills `out` (reusing its storage). `stages` has one entry per stage,
// `targets` one absolute joint target per stage.
HorizonLayout assemble_horizon_qp(const limb::LimbModel& model, std::span<const HorizonStage> stages,
                                  const limb::JointVector& q, const limb::ContactVector& force,
                                  std::span<const limb::JointVector> targets, const CostWeights& weights,
                                  double force_change, const QpLimits& limits, const QpRows& rows,
                                  HorizonWorkspace& work, qp::Problem& out);

}  // namespace limbmpc::mpc
