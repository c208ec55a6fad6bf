// hold_map: the linearised closed loop of the one-step MPC and the simulated
// leg around a held goal (issue "The goal map", item 1).
//
// 1. The operating point. The leg is put at the goal and the paddles placed
//    as a trial places them; then their equilibria are moved so that the
//    forces balance the simulated leg (the planar model read off MuJoCo) with
//    the thigh force on the upper and the shank force on the lower side of
//    the controller's friction cone: the fixed point of the MPC in the hold,
//    where the active set is the one every hold step of the Fig. 4 trials
//    has ("r3:u r4:l"). `--forces normal` keeps the placement's normal-only
//    forces instead. Physics alone then settles it for --settle seconds.
// 2. The plant. From that state, each equilibrium coordinate is stepped by
//    +-delta and MuJoCo runs on for --horizon seconds; the readings at the
//    MPC instants (every 1/rate s, read as a trial reads them) give the
//    sampled step response S(m) = d y(m T) / d x_eq, y = (q, f), by central
//    differences. S(infinity) is compared with the quasistatic sensitivity of
//    the simulated leg (exact derivative) and of the controller's model
//    (Eq. 17/19).
// 3. The controller. The MPC step dx_eq(q, f) at the operating point,
//    differentiated (central differences, fresh controller each solve; the
//    active set is checked to stay the same): G = d dx_eq / d y (4 x 6).
// 4. The closed loop. y(k) = sum_m S(m) du(k-m), du(k) = G y(k): a linear
//    system whose state is the last M steps and their older sum; its
//    eigenvalues, with the quasistatic ones I + G S(inf) and I + G B_model.
//
// Usage: hold_map [--config F] [--set k=v]... [--goal t,s] [--settle s]
//                 [--horizon s] [--delta m] [--forces edge|normal] --out PREFIX
// Writes PREFIX.json (everything) and PREFIX_step.csv (S(m) per entry).
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/config/config.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "limb/equilibrium.hpp"
#include "limb/limb_model.hpp"
#include "limb/linearisation.hpp"
#include "mpc/controller.hpp"
#include "sim/scene.hpp"
#include "sim/world.hpp"

using namespace limbmpc;
using Json = nlohmann::json;

namespace {

struct Options {
  std::string config;
  std::vector<std::string> set;
  std::vector<double> goal;
  double settle = 20.0, horizon = 40.0, delta = 5e-4;
  std::string forces = "edge";
  std::string out;
  std::vector<std::vector<double>> analytic;  // goals for the analytic table
};

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  return v;
}

Json matrix(const Eigen::MatrixXd& m) {
  Json j = Json::array();
  for (int r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    j.push_back(row);
  }
  return j;
}
Json vec(const Eigen::VectorXd& v) {
  Json j = Json::array();
  for (int i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

// y = (q_thigh, q_shank, f_thigh_x, f_thigh_z, f_shank_x, f_shank_z)
Eigen::VectorXd output(const sim::Measurement& m) {
  Eigen::VectorXd y(6);
  y << m.q[0], m.q[1], m.paddles[0].force, m.paddles[1].force;
  return y;
}

struct Held {
  std::unique_ptr<sim::World> world;
  experiment::Placement placement;
  limb::ContactVector target_force;
};

// The world at the operating point, settled.
Held make_held(const sim::Scene& scene, const experiment::Config& cfg, const limb::JointVector& goal,
               const Options& o) {
  Held h;
  h.world = std::make_unique<sim::World>(scene, experiment::world_config(cfg));
  sim::World& w = *h.world;
  w.set_limb_pose(limb::joint_vector(std::vector<double>{goal[0], goal[1]}));
  h.placement = experiment::place_paddles(w);
  h.target_force = h.placement.predicted_force;
  if (o.forces == "edge") {
    const limb::LimbModel truth(h.placement.true_leg), ctrl(experiment::controller_limb(cfg));
    const limb::ContactJacobian J = truth.contact_jacobian(goal);
    const limb::JointVector g = truth.gravity(goal) + truth.passive(goal);
    const limb::ContactVector n = ctrl.contact_normals(goal), c = ctrl.contact_tangents(goal);
    const double mu = cfg.controller.mpc.limits.mu;
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    A.topRows(2) = J.transpose();
    b.head(2) = g;
    A.block<1, 2>(2, 0) = (c.segment<2>(0) + mu * n.segment<2>(0)).transpose();  // thigh: upper side
    A.block<1, 2>(3, 2) = (c.segment<2>(2) - mu * n.segment<2>(2)).transpose();  // shank: lower side
    h.target_force = A.partialPivLu().solve(b);
    for (int i = 0; i < 2; ++i) {
      const limb::Vec2 centre = w.controller().paddle_position(w.data(), i);
      w.controller().set_equilibrium(
          i, centre + w.config().gains[i].stiffness.partialPivLu().solve(limb::Vec2(h.target_force.segment<2>(2 * i))));
    }
  } else if (o.forces != "normal") {
    throw std::invalid_argument("--forces must be edge or normal");
  }
  const long steps = std::lround(o.settle / w.model()->opt.timestep);
  for (long k = 0; k < steps; ++k) w.step();
  return h;
}

// Steps to the next MPC instant as a trial does and reads there.
struct Clock {
  double next = 0.0, period = 1.0 / 3.0;
  void advance(sim::World& w, sim::Measurement& m) {
    const double dt = w.model()->opt.timestep;
    while (w.time() + 0.5 * dt < next) w.step();
    w.step(&m);
    next += period;
  }
};

limb::ContactVector eq_vector(const sim::World& w) {
  limb::ContactVector x(4);
  x << w.controller().equilibrium(0), w.controller().equilibrium(1);
  return x;
}

std::string active_text(const qp::ActiveSet& a) {
  std::string s;
  for (const auto& e : a) {
    // Appends, not "" + std::string: GCC 12 warns falsely (-Wrestrict) on the latter.
    if (!s.empty()) s += ' ';
    s += std::to_string(e.index);
    s += e.upper ? 'u' : 'l';
  }
  return s;
}

Json eigen_list(const Eigen::MatrixXd& A, double period, int count) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + A.rows());
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  Json j = Json::array();
  for (int i = 0; i < std::min<int>(count, static_cast<int>(ev.size())); ++i) {
    const double mag = std::abs(ev[i]), ang = std::arg(ev[i]);
    Json e = {{"re", ev[i].real()}, {"im", ev[i].imag()}, {"abs", mag}, {"arg", ang}};
    e["oscillation_period_s"] = std::abs(ang) > 1e-9 ? 2.0 * M_PI * period / std::abs(ang) : 0.0;
    // |z|^(t/T): e-folding time of growth (+) or decay (-).
    e["efold_time_s"] = mag > 0.0 ? period / std::log(mag) : 0.0;
    j.push_back(e);
  }
  return j;
}


// The operating point of the hold for the simulated leg at q: forces that
// balance it with the thigh force on the upper and the shank force on the
// lower side of the controller's cone (the MPC's fixed point), or the
// placement's normal-only forces.
limb::ContactVector operating_force(const limb::LimbModel& truth, const limb::LimbModel& ctrl, const limb::JointVector& q,
                                    double mu, const std::string& forces) {
  if (forces == "normal") return limb::normal_holding_force(truth, q);
  const limb::ContactJacobian J = truth.contact_jacobian(q);
  const limb::JointVector g = truth.gravity(q) + truth.passive(q);
  const limb::ContactVector n = ctrl.contact_normals(q), c = ctrl.contact_tangents(q);
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  A.topRows(2) = J.transpose();
  b.head(2) = g;
  A.block<1, 2>(2, 0) = (c.segment<2>(0) + mu * n.segment<2>(0)).transpose();  // thigh: upper side
  A.block<1, 2>(3, 2) = (c.segment<2>(2) - mu * n.segment<2>(2)).transpose();  // shank: lower side
  return A.partialPivLu().solve(b);
}

// The MPC step's derivative in the measured y = (q, f) at (q0, f0): central
// differences, a fresh controller for each solve.
struct Gain {
  Eigen::MatrixXd G;
  Eigen::MatrixXd G_des;  // d dx_eq / d dq_des at fixed measured state (4 x 2)
  mpc::MpcStep at;
  bool same_active = true;
};
Gain mpc_gain(const experiment::Config& cfg, const limb::JointVector& goal, const Eigen::VectorXd& y0) {
  auto solve = [&](const Eigen::VectorXd& y, mpc::MpcStep& s, const limb::JointVector* shift = nullptr) {
    mpc::MpcController c(experiment::controller_limb(cfg), cfg.controller.mpc);
    const limb::JointVector q = y.head(2);
    const limb::ContactVector f = y.tail(4);
    limb::JointVector dq_des = goal - q;
    if (shift != nullptr) dq_des += *shift;
    c.step(mpc::MeasuredState{q, f}, dq_des, s);
  };
  Gain g;
  g.G.resize(4, 6);
  solve(y0, g.at);
  for (int c = 0; c < 6; ++c) {
    const double eps = c < 2 ? 1e-6 : 1e-4;
    Eigen::VectorXd yp = y0, ym = y0;
    yp[c] += eps;
    ym[c] -= eps;
    mpc::MpcStep sp, sm;
    solve(yp, sp);
    solve(ym, sm);
    g.same_active &= sp.active == g.at.active && sm.active == g.at.active;
    g.G.col(c) = (sp.dx_eq - sm.dx_eq) / (2.0 * eps);
  }
  g.G_des.resize(4, 2);
  for (int c = 0; c < 2; ++c) {
    limb::JointVector e = limb::JointVector::Zero(2);
    e[c] = 1e-6;
    const limb::JointVector me = -e;
    mpc::MpcStep sp, sm;
    solve(y0, sp, &e);
    solve(y0, sm, &me);
    g.G_des.col(c) = (sp.dx_eq - sm.dx_eq) / 2e-6;
  }
  return g;
}

// The reduced plant: the simulated leg held by the damped paddles, its
// inertia neglected (the paddles' damping makes it overdamped, zeta ~ 4):
//   C dq/dt = -S dq + J'K du,   C = J'DJ + B (paddle hinges turn with their
// links; hip and knee damping), S the exact stiffness of the true leg;
//   df = K (du - J dq) - D J dq/dt.
struct Reduced {
  Eigen::Matrix2d C, S, A;       // A = -C^-1 S
  Eigen::Matrix<double, 2, 4> Bu; // C^-1 J'K
  Eigen::Matrix<double, 4, 2> J;
  Eigen::Matrix4d K, D;
};
Reduced reduced_plant(const experiment::Config& cfg, const limb::LimbModel& truth, const limb::JointVector& q,
                      const limb::ContactVector& f) {
  Reduced r;
  limb::LinearisationOptions exact;
  exact.include_geometric_stiffness = true;
  const limb::Linearisation lt = limb::linearise(truth, q, exact, &f);
  r.J = truth.contact_jacobian(q);
  r.K = truth.stiffness();
  r.D.setZero();
  r.D(0, 0) = r.D(1, 1) = cfg.paddles[0].damping;
  r.D(2, 2) = r.D(3, 3) = cfg.paddles[1].damping;
  const double hinge = cfg.scene.paddle_hinge_damping, joint = 1.0;
  Eigen::Matrix2d B;
  B << hinge + 2 * joint, -joint, -joint, hinge + joint;
  r.C = r.J.transpose() * r.D * r.J + B;
  r.S = lt.stiffness;
  r.A = -r.C.inverse() * r.S;
  r.Bu = r.C.inverse() * r.J.transpose() * r.K;
  return r;
}

// The closed loop of the reduced plant and the MPC gain G, sampled every T
// (x_eq is held between instants; the reading at kT sees u(k-1)):
// z = (dq(kT), u(k-1)), y = (dq, df), u(k) = u(k-1) + G y.
Eigen::MatrixXd reduced_loop(const Reduced& r, const Eigen::MatrixXd& G, double T) {
  // Exact ZOH discretisation of dq' = A dq + Bu u.
  Eigen::MatrixXd Mc = Eigen::MatrixXd::Zero(6, 6);
  Mc.topLeftCorner(2, 2) = r.A;
  Mc.topRightCorner(2, 4) = r.Bu;
  const Eigen::MatrixXd E = (Mc * T).exp();
  const Eigen::Matrix2d Ad = E.topLeftCorner(2, 2);
  const Eigen::Matrix<double, 2, 4> Bd = E.topRightCorner(2, 4);
  // y = Cy dq + Du u(k-1)
  Eigen::Matrix<double, 6, 2> Cy;
  Eigen::Matrix<double, 6, 4> Du;
  Cy.topRows(2).setIdentity();
  Du.topRows(2).setZero();
  Cy.bottomRows(4) = -r.K * r.J - r.D * r.J * r.A;
  Du.bottomRows(4) = r.K - r.D * r.J * r.Bu;
  // u(k) = (I + G Du) u(k-1) + G Cy dq(k); dq(k+1) = Ad dq(k) + Bd u(k).
  const Eigen::Matrix4d Uu = Eigen::Matrix4d::Identity() + G * Du;
  const Eigen::Matrix<double, 4, 2> Uq = G * Cy;
  Eigen::MatrixXd L(6, 6);
  L.topLeftCorner(2, 2) = Ad + Bd * Uq;
  L.topRightCorner(2, 4) = Bd * Uu;
  L.bottomLeftCorner(4, 2) = Uq;
  L.bottomRightCorner(4, 4) = Uu;
  return L;
}

// The same loop with the MPC aiming at the extrapolated pose: dq_des =
// goal - q(k) - kappa (q(k) - q(k-1)); state (dq(kT), u(k-1), dq((k-1)T)).
Eigen::MatrixXd reduced_loop_velocity(const Reduced& r, const Gain& g, double T, double kappa, double sigma = 1.0) {
  const Eigen::MatrixXd L0 = reduced_loop(r, g.G, T);  // (dq, u) -> (dq', u')
  // Rebuild with the extra term: du(k) = G y(k) - kappa G_des (dq(k) - dq(k-1)).
  Eigen::MatrixXd Mc = Eigen::MatrixXd::Zero(6, 6);
  Mc.topLeftCorner(2, 2) = r.A;
  Mc.topRightCorner(2, 4) = r.Bu;
  const Eigen::MatrixXd E = (Mc * T).exp();
  const Eigen::Matrix<double, 2, 4> Bd = E.topRightCorner(2, 4);
  const Eigen::Matrix<double, 4, 2> H = -kappa * g.G_des;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(8, 8);
  L.topLeftCorner(6, 6) = L0;
  // u(k) gains + H dq(k) - H dq(k-1); dq(k+1) gains Bd (H dq(k) - H dq(k-1)).
  L.block(0, 0, 2, 2) += Bd * H;
  L.block(0, 6, 2, 2) = -Bd * H;
  L.block(2, 0, 4, 2) += H;
  L.block(2, 6, 4, 2) = -H;
  L.block(6, 0, 2, 2).setIdentity();  // dq(k) becomes the previous
  // dq_des scaled by sigma: du gains -(sigma - 1) G_des dq(k).
  const Eigen::Matrix<double, 4, 2> P = -(sigma - 1.0) * g.G_des;
  L.block(0, 0, 2, 2) += Bd * P;
  L.block(2, 0, 4, 2) += P;
  return L;
}

double spectral_radius(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--config") o.config = next();
    else if (a == "--set") o.set.push_back(next());
    else if (a == "--goal") o.goal = parse_list(next());
    else if (a == "--settle") o.settle = std::stod(next());
    else if (a == "--horizon") o.horizon = std::stod(next());
    else if (a == "--delta") o.delta = std::stod(next());
    else if (a == "--forces") o.forces = next();
    else if (a == "--out") o.out = next();
    else if (a == "--analytic") {
      std::stringstream ss(next());
      std::string g;
      while (std::getline(ss, g, ';')) o.analytic.push_back(parse_list(g));
    }
    else throw std::invalid_argument("unknown argument " + a);
  }
  if (o.out.empty()) throw std::invalid_argument("--out PREFIX is required");
  const experiment::Config cfg = o.config.empty() ? experiment::parse_config("", "<defaults>", o.set)
                                                  : experiment::load_config(o.config, o.set);
  if (o.goal.empty()) o.goal = cfg.protocol.goal;
  limb::JointVector goal(2);
  goal << o.goal[0], o.goal[1];
  const sim::Scene scene = sim::Scene::load(experiment::scene_path(cfg));
  const double period = 1.0 / cfg.controller.rate_hz;
  const int K = static_cast<int>(std::lround(o.horizon / period));


  if (!o.analytic.empty()) {
    std::ofstream csv(o.out + "_analytic.csv");
    csv << "thigh,shank,knee,forces,ft_over_fn_thigh,ft_over_fn_shank,min_eig_S_true_exact,min_eig_S_true_eq17,"
           "min_eig_S_model,cond_model,open_loop_rate_1ps,mpc_active,mpc_gain_active_same,rho_model_qs,rho_true_qs,"
           "rho_true_qs_eq17,rho_reduced,arg_reduced,period_reduced_s,efold_reduced_s,rho_vel_k0.5,rho_vel_k1,rho_vel_k2,rho_vel_k4\n";
    csv.precision(8);
    for (const auto& gq : o.analytic) {
      limb::JointVector q(2);
      q << gq[0], gq[1];
      sim::World w(scene, experiment::world_config(cfg));
      w.set_limb_pose(limb::joint_vector(std::vector<double>{q[0], q[1]}));
      const limb::LimbModel truth(experiment::simulated_leg(w)), ctrl(experiment::controller_limb(cfg));
      const limb::ContactVector f = operating_force(truth, ctrl, q, cfg.controller.mpc.limits.mu, o.forces);
      Eigen::VectorXd y(6);
      y << q, f;
      const Gain g = mpc_gain(cfg, q, y);
      limb::LinearisationOptions exact;
      exact.include_geometric_stiffness = true;
      const limb::Linearisation lt = limb::linearise(truth, q, exact, &f), lt17 = limb::linearise(truth, q),
                                lc = limb::linearise(ctrl, q);
      auto min_eig = [](const Eigen::MatrixXd& S) {
        return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (S + S.transpose())).eigenvalues().minCoeff();
      };
      Eigen::MatrixXd Bt(6, 4), Bt17(6, 4), Bm(6, 4);
      Bt << lt.dq_dxeq, lt.df_dxeq;
      Bt17 << lt17.dq_dxeq, lt17.df_dxeq;
      Bm << lc.dq_dxeq, lc.df_dxeq;
      const Eigen::Matrix4d I4 = Eigen::Matrix4d::Identity();
      const Reduced r = reduced_plant(cfg, truth, q, f);
      const Eigen::EigenSolver<Eigen::Matrix2d> ol(r.A);
      const double rate = ol.eigenvalues().real().maxCoeff();
      const Eigen::MatrixXd L = reduced_loop(r, g.G, period);
      const Eigen::EigenSolver<Eigen::MatrixXd> es(L, false);
      int best = 0;
      for (int i = 1; i < L.rows(); ++i)
        if (std::abs(es.eigenvalues()[i]) > std::abs(es.eigenvalues()[best])) best = i;
      const std::complex<double> z = es.eigenvalues()[best];
      const limb::ContactVector n = ctrl.contact_normals(q), c = ctrl.contact_tangents(q);
      auto ratio = [&](int i) { return c.segment<2>(2 * i).dot(f.segment<2>(2 * i)) / -n.segment<2>(2 * i).dot(f.segment<2>(2 * i)); };
      csv << q[0] << ',' << q[1] << ',' << q[1] - q[0] << ',' << o.forces << ',' << ratio(0) << ',' << ratio(1) << ','
          << min_eig(lt.stiffness) << ',' << min_eig(lt17.stiffness) << ',' << min_eig(lc.stiffness) << ','
          << lc.condition_number << ',' << rate << ',' << active_text(g.at.active) << ',' << g.same_active << ','
          << spectral_radius(I4 + g.G * Bm) << ',' << spectral_radius(I4 + g.G * Bt) << ','
          << spectral_radius(I4 + g.G * Bt17) << ',' << std::abs(z) << ',' << std::abs(std::arg(z)) << ','
          << (std::abs(std::arg(z)) > 1e-9 ? 2 * M_PI * period / std::abs(std::arg(z)) : 0.0) << ','
          << period / std::log(std::abs(z));
      for (double kappa : {0.5, 1.0, 2.0, 4.0}) csv << ',' << spectral_radius(reduced_loop_velocity(r, g, period, kappa));
      csv << "\n";
      std::ofstream scan(o.out + "_scan.csv", std::ios::app);
      for (double sigma : {1.0, 0.7, 0.5, 0.3, 0.2})
        for (double kappa : {0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0})
          scan << q[0] << ',' << q[1] << ',' << sigma << ',' << kappa << ','
               << spectral_radius(reduced_loop_velocity(r, g, period, kappa, sigma)) << "\n";
    }
    std::cout << "wrote " << o.out << "_analytic.csv\n";
    return 0;
  }

  Json out;
  out["goal"] = vec(goal);
  out["forces"] = o.forces;
  out["period_s"] = period;
  out["delta_m"] = o.delta;

  // 1. The operating point.
  Held base = make_held(scene, cfg, goal, o);
  sim::Measurement m;
  Clock clock{base.world->time(), period};
  clock.advance(*base.world, m);
  const Eigen::VectorXd y0 = output(m);
  const limb::ContactVector x0 = eq_vector(*base.world);
  out["target_force"] = vec(base.target_force);
  out["y0"] = vec(y0);
  out["x_eq0"] = vec(x0);
  out["q_error_at_operating_point"] = vec(y0.head(2) - goal);
  // Drift of the unperturbed operating point over the horizon.
  std::vector<Eigen::VectorXd> y_base(K + 1);
  y_base[0] = y0;
  for (int k = 1; k <= K; ++k) {
    clock.advance(*base.world, m);
    y_base[k] = output(m);
  }
  out["drift_over_horizon"] = vec(y_base[K] - y0);
  {
    std::ofstream csv(o.out + "_base.csv");
    csv << "m,t,q_thigh,q_shank,f_thigh_x,f_thigh_z,f_shank_x,f_shank_z\n";
    csv.precision(10);
    for (int k = 0; k <= K; ++k) {
      csv << k << ',' << k * period;
      for (int r = 0; r < 6; ++r) csv << ',' << y_base[k][r];
      csv << "\n";
    }
  }

  // 2. Sampled step responses.
  std::vector<Eigen::MatrixXd> S(K + 1, Eigen::MatrixXd::Zero(6, 4));
  for (int j = 0; j < 4; ++j) {
    std::vector<Eigen::VectorXd> ys[2];
    for (int s = 0; s < 2; ++s) {
      const double sign = s == 0 ? 1.0 : -1.0;
      Held h = make_held(scene, cfg, goal, o);
      sim::Measurement mm;
      Clock c{h.world->time(), period};
      c.advance(*h.world, mm);
      limb::Vec2 e = h.world->controller().equilibrium(j / 2);
      e[j % 2] += sign * o.delta;
      h.world->controller().set_equilibrium(j / 2, e);
      ys[s].resize(K + 1);
      ys[s][0] = output(mm);
      for (int k = 1; k <= K; ++k) {
        c.advance(*h.world, mm);
        ys[s][k] = output(mm);
      }
      if (h.world->faulted()) std::cerr << "fault: " << h.world->fault() << "\n";
    }
    for (int k = 0; k <= K; ++k) S[k].col(j) = (ys[0][k] - ys[1][k]) / (2.0 * o.delta);
  }
  {
    std::ofstream csv(o.out + "_step.csv");
    csv << "m,t";
    const char* yn[6] = {"q_thigh", "q_shank", "f_thigh_x", "f_thigh_z", "f_shank_x", "f_shank_z"};
    const char* xn[4] = {"xeq_thigh_x", "xeq_thigh_z", "xeq_shank_x", "xeq_shank_z"};
    for (auto* a : yn)
      for (auto* b : xn) csv << ',' << a << "/" << b;
    csv << "\n";
    csv.precision(10);
    for (int k = 0; k <= K; ++k) {
      csv << k << ',' << k * period;
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 4; ++c) csv << ',' << S[k](r, c);
      csv << "\n";
    }
  }
  const Eigen::MatrixXd S_inf = S[K];
  out["S_final"] = matrix(S_inf);
  out["S_first"] = matrix(S[1]);
  // Fraction of the final response reached after one period, per output row
  // (ratio of Frobenius norms of the q rows and of the f rows).
  out["q_response_after_one_period"] = S[1].topRows(2).norm() / S_inf.topRows(2).norm();
  out["f_response_after_one_period"] = S[1].bottomRows(4).norm() / S_inf.bottomRows(4).norm();
  out["S_change_last_10pct"] = (S[K] - S[K - K / 10]).norm() / S_inf.norm();

  // Quasistatic sensitivities: the simulated leg (exact, with the geometric
  // term) and the controller's model (Eq. 17 / Eq. 19).
  const limb::LimbModel truth(base.placement.true_leg), ctrl_model(experiment::controller_limb(cfg));
  const limb::JointVector q0 = y0.head(2);
  const limb::ContactVector f0 = y0.tail(4);
  limb::LinearisationOptions exact;
  exact.include_geometric_stiffness = true;
  const limb::Linearisation lt = limb::linearise(truth, q0, exact, &f0);
  const limb::Linearisation lt17 = limb::linearise(truth, q0);
  const limb::Linearisation lc = limb::linearise(ctrl_model, q0, cfg.controller.mpc.geometric_stiffness
                                                                      ? exact
                                                                      : limb::LinearisationOptions{},
                                                 &f0);
  Eigen::MatrixXd B_true(6, 4), B_true17(6, 4), B_model(6, 4);
  B_true << lt.dq_dxeq, lt.df_dxeq;
  B_true17 << lt17.dq_dxeq, lt17.df_dxeq;
  B_model << lc.dq_dxeq, lc.df_dxeq;
  out["B_true_exact"] = matrix(B_true);
  out["B_true_eq17"] = matrix(B_true17);
  out["B_model"] = matrix(B_model);
  out["cond_true"] = lt.condition_number;
  out["cond_model"] = lc.condition_number;
  out["true_leg"] = {{"thigh_com_fraction", base.placement.true_leg.links[0].com_fraction},
                     {"shank_com_fraction", base.placement.true_leg.links[1].com_fraction},
                     {"shank_mass", base.placement.true_leg.links[1].mass},
                     {"thigh_mass", base.placement.true_leg.links[0].mass}};
  // First-order time constants of the leg held by the damped paddles, the
  // leg's inertia neglected: (J'DJ + B) qdot = -S_true (q - q*), with B the
  // paddle hinges (they turn with their links) and the hip and knee damping.
  {
    const limb::ContactJacobian J = truth.contact_jacobian(q0);
    Eigen::Matrix4d D = Eigen::Matrix4d::Zero();
    D(0, 0) = D(1, 1) = cfg.paddles[0].damping;
    D(2, 2) = D(3, 3) = cfg.paddles[1].damping;
    Eigen::Matrix2d B;
    const double hinge = cfg.scene.paddle_hinge_damping, joint = 1.0;
    B << hinge + 2 * joint, -joint, -joint, hinge + joint;
    const Eigen::Matrix2d Dq = J.transpose() * D * J + B;
    const Eigen::Matrix2d St = lt.stiffness;
    const Eigen::EigenSolver<Eigen::Matrix2d> es(Dq.inverse() * St);
    Json tc = Json::array();
    for (int i = 0; i < 2; ++i) tc.push_back({{"rate_re", es.eigenvalues()[i].real()},
                                              {"rate_im", es.eigenvalues()[i].imag()},
                                              {"time_constant_s", 1.0 / es.eigenvalues()[i].real()}});
    out["first_order_time_constants"] = tc;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> ss(0.5 * (lt.stiffness + lt.stiffness.transpose()));
    out["true_stiffness_eigenvalues"] = vec(ss.eigenvalues());
  }

  // 3. The MPC's gain.
  auto solve = [&](const limb::JointVector& q, const limb::ContactVector& f, mpc::MpcStep& s) {
    mpc::MpcController c(experiment::controller_limb(cfg), cfg.controller.mpc);
    c.step(mpc::MeasuredState{q, f}, goal - q, s);
  };
  mpc::MpcStep s0;
  solve(q0, f0, s0);
  out["mpc_at_operating_point"] = {{"dx_eq", vec(s0.dx_eq)},
                                   {"kind", mpc::to_string(s0.kind)},
                                   {"active", active_text(s0.active)},
                                   {"q_predicted", vec(s0.q_predicted)}};
  Eigen::MatrixXd G(4, 6);
  bool same_active = true;
  for (int c = 0; c < 6; ++c) {
    const double eps = c < 2 ? 1e-6 : 1e-4;
    Eigen::VectorXd yp = y0, ym = y0;
    yp[c] += eps;
    ym[c] -= eps;
    mpc::MpcStep sp, sm;
    solve(yp.head(2), yp.tail(4), sp);
    solve(ym.head(2), ym.tail(4), sm);
    same_active &= active_text(sp.active) == active_text(s0.active) && active_text(sm.active) == active_text(s0.active);
    G.col(c) = (sp.dx_eq - sm.dx_eq) / (2.0 * eps);
  }
  out["G"] = matrix(G);
  out["G_active_set_unchanged"] = same_active;

  // 4. Closed loops.
  const Eigen::Matrix4d I4 = Eigen::Matrix4d::Identity();
  out["eig_model_quasistatic"] = eigen_list(I4 + G * B_model, period, 4);
  out["eig_true_quasistatic"] = eigen_list(I4 + G * B_true, period, 4);
  out["eig_true_quasistatic_eq17"] = eigen_list(I4 + G * B_true17, period, 4);
  out["eig_measured_quasistatic"] = eigen_list(I4 + G * S_inf, period, 4);
  const int M = K;
  const int n = 4 * (M + 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int mm = 1; mm <= M; ++mm) A.block(0, 4 * (mm - 1), 4, 4) = G * S[mm];
  A.block(0, 4 * M, 4, 4) = G * S_inf;
  for (int mm = 1; mm < M; ++mm) A.block(4 * mm, 4 * (mm - 1), 4, 4).setIdentity();
  A.block(4 * M, 4 * M, 4, 4).setIdentity();
  A.block(4 * M, 4 * (M - 1), 4, 4) += Eigen::Matrix4d::Identity();
  out["eig_measured_dynamic"] = eigen_list(A, period, 8);


  // The reduced plant at the operating point (goal, target force): its
  // sampled step response beside the measured one, and its closed loop.
  {
    const limb::Vec2 gq = goal;
    const Reduced r = reduced_plant(cfg, truth, gq, base.target_force);
    Eigen::MatrixXd Mc = Eigen::MatrixXd::Zero(6, 6);
    Mc.topLeftCorner(2, 2) = r.A;
    Mc.topRightCorner(2, 4) = r.Bu;
    const Eigen::MatrixXd E = (Mc * period).exp();
    const Eigen::Matrix2d Ad = E.topLeftCorner(2, 2);
    const Eigen::Matrix<double, 2, 4> Bd = E.topRightCorner(2, 4);
    std::ofstream csv(o.out + "_reduced_step.csv");
    csv << "m,t";
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 4; ++b) csv << ",y" << a << "/u" << b;
    csv << "\n";
    csv.precision(10);
    Eigen::Matrix<double, 2, 4> dq = Eigen::Matrix<double, 2, 4>::Zero();
    for (int k = 0; k <= K; ++k) {
      Eigen::Matrix<double, 6, 4> y;
      y.topRows(2) = dq;
      y.bottomRows(4) = k == 0 ? Eigen::Matrix4d::Zero().eval()
                               : (r.K * (Eigen::Matrix4d::Identity() - r.J * dq) - r.D * r.J * (r.A * dq + r.Bu)).eval();
      csv << k << ',' << k * period;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 4; ++b) csv << ',' << y(a, b);
      csv << "\n";
      dq = Ad * dq + Bd;
    }
    Eigen::VectorXd yop(6);
    yop << gq, base.target_force;
    const Gain g = mpc_gain(cfg, goal, yop);
    out["reduced"] = {{"open_loop_A", matrix(r.A)},
                      {"open_loop_rates", eigen_list(r.A, 1.0, 2)},
                      {"S_exact", matrix(r.S)},
                      {"G_at_operating_point", matrix(g.G)},
                      {"mpc_active", active_text(g.at.active)},
                      {"eig_closed_loop", eigen_list(reduced_loop(r, g.G, period), period, 6)}};
  }

  std::ofstream(o.out + ".json") << out.dump(2) << "\n";
  std::cout << out.dump(2) << "\n";
  return 0;
}
