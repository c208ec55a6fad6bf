#include "mpc/model_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace limbmpc::mpc {
namespace {

class ScaledPassive final : public limb::PassiveMoment {
 public:
  ScaledPassive(std::shared_ptr<const limb::PassiveMoment> base, double scale)
      : base_(std::move(base)), scale_(scale) {}
  limb::JointVector moment(const limb::JointVector& q) const override { return scale_ * base_->moment(q); }
  limb::JointMatrix jacobian(const limb::JointVector& q) const override { return scale_ * base_->jacobian(q); }

 private:
  std::shared_ptr<const limb::PassiveMoment> base_;
  double scale_;
};

limb::LimbParams energy_form(limb::LimbParams p, double length_factor) {
  p.gravity_form = limb::GravityForm::energy_gradient;
  p.passive = nullptr;
  for (auto& link : p.links) {
    link.length *= length_factor;
    link.reach *= length_factor;
  }
  return p;
}

// Joint-torque rows (paper_eq20) to absolute-angle rows: (T'v)_i = v_i - v_{i+1}.
limb::JointVector to_absolute(const limb::JointVector& v) {
  limb::JointVector out = v;
  for (int i = 0; i + 1 < v.size(); ++i) out[i] -= v[i + 1];
  return out;
}

}  // namespace

std::shared_ptr<const limb::PassiveMoment> scaled_passive(std::shared_ptr<const limb::PassiveMoment> base,
                                                          double scale) {
  if (!base) return nullptr;
  return std::make_shared<ScaledPassive>(std::move(base), scale);
}

ModelEstimator::ModelEstimator(limb::LimbParams nominal, EstimatorSettings settings)
    : nominal_(std::move(nominal)),
      settings_(settings),
      energy_(energy_form(nominal_, 1.0)),
      longer_(energy_form(nominal_, 2.0)),
      nominal_model_(nominal_) {
  info_ = Eigen::Matrix4d::Identity() / (settings_.prior_sd * settings_.prior_sd);
}

void ModelEstimator::observe(const limb::JointVector& q, const limb::ContactVector& f, const limb::ContactVector* dx) {
  const int m = energy_.joints(), nd = energy_.contact_rows();
  const bool step = dx != nullptr && have_previous_;
  const int rows = m + (step ? nd : 0);
  Rows phi = Rows::Zero(rows, 4);
  Col e(rows), w(rows);
  // J = J_d + c_l J_L: exactly affine in the length scale (contacts at measured distances).
  const limb::ContactJacobian j1 = energy_.contact_jacobian(q), j2 = longer_.contact_jacobian(q);
  const limb::ContactJacobian jl = j2 - j1, jd = j1 - jl;
  const limb::ContactJacobian j = jd + theta_[1] * jl;
  // 1. Static balance in absolute angles, a g0 + c_p h0 = J'f, J at the
  //    current length estimate: the gravity and passive scales.
  const limb::JointVector g0 = energy_.gravity(q);
  phi.block(0, 0, m, 1) = g0;
  limb::JointVector h0 = limb::JointVector::Zero(m);
  if (nominal_.passive) {
    const limb::JointVector h = nominal_model_.passive(q);
    h0 = nominal_.gravity_form == limb::GravityForm::paper_eq20 ? to_absolute(h) : h;
    phi.block(0, 2, m, 1) = h0;
  }
  e.head(m) = j.transpose() * f - theta_[0] * g0 - theta_[2] * h0;
  w.head(m).setConstant(1.0 / (settings_.torque_sd * settings_.torque_sd));
  // 2. The force change across the step, df = c_k K0 (dx - (J_d + c_l J_L) dq):
  //    the stiffness and, through J_L dq (how far the distal paddles' contacts
  //    move when a proximal link turns), the length; linearised at the estimate.
  if (step) {
    const limb::JointVector dq = q - q_prev_;
    const limb::ContactVector stretch = *dx - j * dq;
    const limb::ContactMatrix& k0 = nominal_model_.stiffness();
    phi.block(m, 3, nd, 1) = k0 * stretch;
    phi.block(m, 1, nd, 1) = -theta_[3] * (k0 * (jl * dq));
    e.segment(m, nd) = (f - f_prev_) - theta_[3] * (k0 * stretch);
    w.segment(m, nd).setConstant(1.0 / (settings_.force_sd * settings_.force_sd));
  }
  update(phi, e, w);
  q_prev_ = q;
  f_prev_ = f;
  have_previous_ = true;
}

void ModelEstimator::update(const Rows& phi, const Col& residual, const Col& w) {
  const Eigen::Matrix4d step_info = phi.transpose() * w.asDiagonal() * phi;
  const Eigen::Vector4d gradient = phi.transpose() * (w.asDiagonal() * residual);
  // Forget only along the directions this step excites.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(step_info);
  Eigen::Matrix4d projector = Eigen::Matrix4d::Zero();
  excited_ = 0;
  for (int k = 0; k < 4; ++k)
    if (eig.eigenvalues()[k] >= settings_.excitation) {
      projector += eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose();
      ++excited_;
    }
  if (excited_ > 0) {
    const Eigen::Matrix4d p = Eigen::Matrix4d::Identity() - (1.0 - std::sqrt(settings_.forgetting)) * projector;
    info_ = p * info_ * p;
  }
  info_ += step_info;
  info_ = 0.5 * (info_ + info_.transpose()).eval();
  theta_ += info_.ldlt().solve(gradient);
  theta_[1] = std::clamp(theta_[1], settings_.min_scale, settings_.max_scale);
  // a = c_m c_l: bound c_m, not a.
  theta_[0] = std::clamp(theta_[0], settings_.min_scale * theta_[1], settings_.max_scale * theta_[1]);
  theta_[2] = std::clamp(theta_[2], 0.0, settings_.max_passive);
  theta_[3] = std::clamp(theta_[3], settings_.min_scale, settings_.max_scale);
}

ModelScales ModelEstimator::scales() const { return ModelScales{theta_[0] / theta_[1], theta_[1], theta_[2], theta_[3]}; }

limb::LimbParams ModelEstimator::adapted() const {
  const ModelScales s = scales();
  limb::LimbParams p = nominal_;
  for (auto& link : p.links) {
    link.mass *= s.mass;
    link.length *= s.length;
    link.reach *= s.length;
  }
  for (auto& c : p.contacts) {
    // Contacts stay at their measured distances, on the (scaled) link.
    c.distance = std::min(c.distance, p.links[c.link].contact_reach());
    c.stiffness *= s.stiffness;
  }
  p.passive = scaled_passive(nominal_.passive, s.passive);
  return p;
}

}  // namespace limbmpc::mpc
