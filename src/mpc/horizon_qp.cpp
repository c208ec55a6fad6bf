#include "mpc/horizon_qp.hpp"

#include <limits>
#include <stdexcept>

namespace limbmpc::mpc {

HorizonLayout assemble_horizon_qp(const limb::LimbModel& model, std::span<const HorizonStage> stages,
                                  const limb::JointVector& q, const limb::ContactVector& force,
                                  std::span<const limb::JointVector> targets, const CostWeights& wt,
                                  double force_change, const QpLimits& lim, const QpRows& groups,
                                  HorizonWorkspace& work, qp::Problem& out) {
  const int m = model.joints(), n = model.contacts(), nd = model.contact_rows();
  const int N = static_cast<int>(stages.size());
  if (N < 1 || static_cast<int>(targets.size()) != N)
    throw std::invalid_argument("the horizon QP needs one stage and one target per stage");
  if (static_cast<int>(lim.joint.size()) != m)
    throw std::invalid_argument("QpLimits.joint needs one [min, max] per joint");
  const int pairs = n * (n - 1) / 2;
  const int residuals = m + nd + pairs + nd;  // tracking, force, normal difference, force change
  const int nu = N * nd;

  // Stacked stage residuals r = c + S u and their weights.
  work.S.setZero(N * residuals, nu);
  work.WS.resize(N * residuals, nu);
  work.c.setZero(N * residuals);
  work.w.resize(N * residuals);
  for (int k = 0; k < N; ++k) {
    const int r0 = k * residuals;
    const limb::ContactVector& nk = stages[k].normals;
    work.w.segment(r0, m).setConstant(wt.alpha);
    work.w.segment(r0 + m, nd).setConstant(wt.beta);
    work.w.segment(r0 + m + nd, pairs).setConstant(wt.gamma);
    work.w.segment(r0 + m + nd + pairs, nd).setConstant(force_change);
    work.c.segment(r0, m) = q - targets[k];
    work.c.segment(r0 + m, nd) = force;
    int p = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j, ++p)
        work.c[r0 + m + nd + p] = nk.segment<2>(2 * i).dot(force.segment<2>(2 * i)) -
                                  nk.segment<2>(2 * j).dot(force.segment<2>(2 * j));
    for (int s = 0; s <= k; ++s) {
      const auto& Q = stages[s].lin.dq_dxeq;
      const auto& F = stages[s].lin.df_dxeq;
      work.S.block(r0, s * nd, m, nd) = Q;
      work.S.block(r0 + m, s * nd, nd, nd) = F;
      p = 0;
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j, ++p)
          work.S.block(r0 + m + nd + p, s * nd, 1, nd) =
              nk[2 * i] * F.row(2 * i) + nk[2 * i + 1] * F.row(2 * i + 1) - nk[2 * j] * F.row(2 * j) -
              nk[2 * j + 1] * F.row(2 * j + 1);
    }
    work.S.block(r0 + m + nd + pairs, k * nd, nd, nd) = stages[k].lin.df_dxeq;
  }
  // ||r||_W^2 = u'S'WSu + 2c'WSu + const: H = 2 S'WS, g = 2 S'Wc.
  work.WS.noalias() = work.w.asDiagonal() * work.S;
  out.H.resize(nu, nu);
  out.g.resize(nu);
  out.H.noalias() = work.S.transpose() * work.WS;
  out.H *= 2.0;
  out.g.noalias() = work.WS.transpose() * work.c;
  out.g *= 2.0;
  // Exactly symmetric, for the solver's check (in place: no temporary).
  for (int i = 0; i < nu; ++i)
    for (int j = i + 1; j < nu; ++j) out.H(i, j) = out.H(j, i) = 0.5 * (out.H(i, j) + out.H(j, i));

  HorizonLayout layout;
  layout.stages = N;
  layout.stage.joint_begin = 0;
  layout.stage.joint_count = m;
  layout.stage.friction_begin = m;
  layout.stage.friction_count = groups.friction_cone ? 2 * n : 0;
  layout.stage.normal_begin = m + layout.stage.friction_count;
  layout.stage.normal_count = groups.normal_band ? n : 0;
  const int per = layout.per_stage();
  out.A.setZero(layout.rows(), nu);
  out.l.resize(layout.rows());
  out.u.resize(layout.rows());

  // Cumulative sensitivities of q_{k+1} and f_{k+1} to u, built stage by stage.
  work.cum_q.setZero(m, nu);
  work.cum_f.setZero(nd, nu);
  const limb::JointVector theta = relative_angles(q);
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < N; ++k) {
    work.cum_q.middleCols(k * nd, nd) = stages[k].lin.dq_dxeq;
    work.cum_f.middleCols(k * nd, nd) = stages[k].lin.df_dxeq;
    const int b = k * per;
    for (int j = 0; j < m; ++j) {
      if (j == 0) out.A.row(b) = work.cum_q.row(0);
      else out.A.row(b + j) = work.cum_q.row(j) - work.cum_q.row(j - 1);
      out.l[b + j] = lim.joint[j].first - theta[j];
      out.u[b + j] = lim.joint[j].second - theta[j];
    }
    for (int i = 0; i < n; ++i) {
      const limb::Vec2 ni = stages[k].normals.segment<2>(2 * i), ci = stages[k].tangents.segment<2>(2 * i);
      const limb::Vec2 fi = force.segment<2>(2 * i);
      const limb::Vec2 lower_side = ci - lim.mu * ni, upper_side = ci + lim.mu * ni;
      if (groups.friction_cone) {
        const int r = b + layout.stage.friction_begin + 2 * i;
        out.A.row(r) = lower_side[0] * work.cum_f.row(2 * i) + lower_side[1] * work.cum_f.row(2 * i + 1);
        out.l[r] = -lower_side.dot(fi);
        out.u[r] = inf;
        out.A.row(r + 1) = upper_side[0] * work.cum_f.row(2 * i) + upper_side[1] * work.cum_f.row(2 * i + 1);
        out.l[r + 1] = -inf;
        out.u[r + 1] = -upper_side.dot(fi);
      }
      if (groups.normal_band) {
        const int r = b + layout.stage.normal_begin + i;
        out.A.row(r) = -ni[0] * work.cum_f.row(2 * i) - ni[1] * work.cum_f.row(2 * i + 1);
        out.l[r] = lim.f_break + ni.dot(fi);
        out.u[r] = lim.f_discomfort + ni.dot(fi);
      }
    }
  }
  out.lb.setConstant(nu, groups.step_limit ? -lim.step : -inf);
  out.ub.setConstant(nu, groups.step_limit ? lim.step : inf);
  return layout;
}

}  // namespace limbmpc::mpc
