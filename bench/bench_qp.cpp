// QP benchmark: the same Fig. 2 QPs solved by the active-set solver (cold,
// and warm from the previous MPC step's active set) and by NLopt's SLSQP,
// with per-solve median and p99 times and the worst error against the exact
// long-double reference.
//
//   build/bench/bench_qp [--recorded] [--sequences N] [--steps L] [--repeats R] [--seed S]
//   build/bench/bench_qp --horizon N [--repeats R] [--slsqp-every E]
//
// --recorded (the default set since the MPC exists): the QPs the MPC really
// assembled in MuJoCo trials of Goal 1 and Goal 2 at 500, 1000 and 2000 N/m,
// each trial one sequence in the order they were solved.
// --synthetic: N sequences of L Fig. 2 QPs with the paper's weights, each
// step drifting the leg state as one MPC step would.
// --horizon N: the condensed QPs horizon_mpc with N stages assembled in the
// same six trials (N nd unknowns, 8 N rows); checked by their KKT residuals
// (the long-double reference enumerates active sets: too many here) and
// against SLSQP's answer, which is timed on every E-th QP (default 10, once:
// it takes tens of ms each).
// Each QP is solved R times (R/20 for SLSQP) and timed two ways:
//   per solve - every solve timed by itself with steady_clock, less the
//               median time of an empty timed region (printed); median and
//               p99 over all solves of all QPs;
//   batch     - one timed loop of R solves per QP, divided by R (no clock
//               overhead); median and p99 over QPs of those means.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "qp/active_set_solver.hpp"
#include "qp/kkt.hpp"
#include "qp/nlopt_solver.hpp"
#include "support/qp_generators.hpp"
#include "support/reference_qp.hpp"
#include "experiment/protocol/trial.hpp"

namespace {

using namespace limbmpc;
using Clock = std::chrono::steady_clock;

double quantile(std::vector<double> s, double q) {
  std::sort(s.begin(), s.end());
  if (s.empty()) return 0.0;
  return s[std::min(s.size() - 1, static_cast<std::size_t>(q * (s.size() - 1) + 0.5))];
}

struct Series {
  std::vector<double> solves;  // one entry per solve, timed alone, overhead subtracted
  std::vector<double> batches; // one entry per QP: mean of a timed loop of solves
  double worst_error = 0.0;
  int optimal = 0, agreed_infeasible = 0, disagreed = 0;
};

void record(Series& series, const qp::Result& r, const testing::ReferenceSolution& ref) {
  if (!ref.feasible) {
    (r.status == qp::Status::optimal ? series.disagreed : series.agreed_infeasible)++;
    return;
  }
  if (r.status != qp::Status::optimal) {
    ++series.disagreed;
    return;
  }
  ++series.optimal;
  series.worst_error = std::max(series.worst_error, testing::relative_x_error(r.x, ref.x));
}

// Fences keep the compiler from moving work across the clock reads.
template <class Work>
double timed(Work&& work) {
  const auto start = Clock::now();
  std::atomic_signal_fence(std::memory_order_seq_cst);
  work();
  std::atomic_signal_fence(std::memory_order_seq_cst);
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Median cost of timing nothing: what every per-solve sample includes on top of the solve.
double timer_overhead() {
  std::vector<double> empty(200000);
  for (double& e : empty) e = timed([] {});
  return quantile(std::move(empty), 0.5);
}

template <class Solve>
void time_solves(Series& series, int repeats, double overhead, Solve&& solve) {
  for (int k = 0; k < repeats; ++k) series.solves.push_back(timed(solve) - overhead);
  series.batches.push_back(timed([&] {
                             for (int k = 0; k < repeats; ++k) solve();
                           }) /
                           repeats);
}

void print(const char* name, const Series& s) {
  std::printf("%-22s %9.3f %9.3f %9.3f %9.3f %8d %10d %10d %12.2e\n", name, quantile(s.solves, 0.5) * 1e6,
              quantile(s.solves, 0.99) * 1e6, quantile(s.batches, 0.5) * 1e6, quantile(s.batches, 0.99) * 1e6,
              s.optimal, s.agreed_infeasible, s.disagreed, s.worst_error);
}

}  // namespace

// The horizon QPs: timed like the others, judged by KKT and SLSQP.
int bench_horizon(int stages, int repeats, int slsqp_every) {
  const sim::Scene scene = sim::Scene::load(sim::default_scene_path());
  std::vector<std::vector<qp::Problem>> problems;
  for (const char* goal : {"[0.628,0.385]", "[0.471,-0.443]"})
    for (const char* k : {"500", "1000", "2000"}) {
      const std::string sk = k;
      const experiment::Config config = experiment::parse_config(
          "", "<bench>",
          {std::string("protocol.goal=") + goal, "paddles[0].stiffness=" + sk, "paddles[1].stiffness=" + sk,
           "controller.type=horizon_mpc", "controller.horizon_mpc.stages=" + std::to_string(stages)});
      std::vector<qp::Problem> sequence;
      experiment::run_trial(scene, config, experiment::TrialHooks{&sequence, nullptr});
      problems.push_back(std::move(sequence));
    }
  qp::ActiveSetSolver solver;
  qp::NloptSolver nlopt;
  qp::Result result, slsqp_result;
  Series cold, warm, slsqp;
  double worst_kkt = 0.0, worst_vs_slsqp = 0.0;
  int variables = 0, rows = 0, not_optimal = 0, slsqp_not_optimal = 0;
  const double overhead = timer_overhead();
  std::size_t total = 0;
  for (const auto& sq : problems) total += sq.size();
  for (Series* s : {&cold, &warm}) s->solves.reserve(total * repeats);
  std::size_t index = 0;
  for (const auto& sequence : problems) {
    qp::ActiveSet previous;
    bool have_previous = false;
    for (const qp::Problem& p : sequence) {
      variables = p.variables();
      rows = p.rows();
      time_solves(cold, repeats, overhead, [&] { solver.solve(p, result, nullptr); });
      const qp::ActiveSet guess = previous;
      time_solves(warm, repeats, overhead, [&] { solver.solve(p, result, have_previous ? &guess : nullptr); });
      if (result.status == qp::Status::optimal) {
        ++warm.optimal;
        worst_kkt = std::max(worst_kkt, qp::kkt_residuals(p, result).worst());
        previous = result.active;
        have_previous = true;
      } else {
        ++not_optimal;
      }
      if (index++ % static_cast<std::size_t>(slsqp_every) == 0) {
        time_solves(slsqp, 1, overhead, [&] { nlopt.solve(p, slsqp_result, nullptr); });
        if (slsqp_result.status == qp::Status::optimal && result.status == qp::Status::optimal) {
          ++slsqp.optimal;
          worst_vs_slsqp = std::max(worst_vs_slsqp, testing::relative_x_error(result.x, slsqp_result.x));
        } else if (slsqp_result.status != qp::Status::optimal) {
          ++slsqp_not_optimal;
        }
      }
    }
  }
  std::printf("%zu horizon QPs (N = %d stages: n = %d, %d rows), recorded from 6 MuJoCo trials of horizon_mpc "
              "(Goals 1 and 2 at 500, 1000, 2000 N/m), %d repeats per QP; SLSQP once on every %d-th QP (%zu QPs)\n\n",
              total, stages, variables, rows, repeats, slsqp_every, slsqp.solves.size());
  std::printf("| solver | solve median (us) | solve p99 (us) | batch median (us) | batch p99 (us) |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  auto row = [](const char* name, const Series& s) {
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f |\n", name, quantile(s.solves, 0.5) * 1e6,
                quantile(s.solves, 0.99) * 1e6, quantile(s.batches, 0.5) * 1e6, quantile(s.batches, 0.99) * 1e6);
  };
  row("active_set cold", cold);
  row("active_set warm (previous step's active set)", warm);
  row("nlopt SLSQP (scaled)", slsqp);
  std::printf("\nactive set: %d of %zu optimal (%d not), worst KKT residual %.2e; SLSQP: %d compared, %d not "
              "optimal, worst relative difference in x from the active set's %.2e\n",
              warm.optimal, total, not_optimal, worst_kkt, slsqp.optimal, slsqp_not_optimal, worst_vs_slsqp);
  std::printf("speed-up over SLSQP (solve median): cold %.0fx, warm %.0fx\n",
              quantile(slsqp.solves, 0.5) / quantile(cold.solves, 0.5),
              quantile(slsqp.solves, 0.5) / quantile(warm.solves, 0.5));
  std::printf("(solve: every solve timed alone, less the empty timed region's median of %.1f ns; batch: per QP one "
              "timed loop of its repeats over their number)\n",
              overhead * 1e9);
  return 0;
}

int main(int argc, char** argv) {
  int sequences = 200, steps = 20, repeats = 200, seed = 1, horizon = 0, slsqp_every = 10;
  bool recorded = true;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--recorded" || flag == "--synthetic") {
      recorded = flag == "--recorded";
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", argv[i]);
      return 2;
    }
    const int value = std::atoi(argv[++i]);
    if (flag == "--sequences") sequences = value;
    else if (flag == "--steps") steps = value;
    else if (flag == "--repeats") repeats = value;
    else if (flag == "--seed") seed = value;
    else if (flag == "--horizon") horizon = value;
    else if (flag == "--slsqp-every") slsqp_every = std::max(1, value);
    else {
      std::fprintf(stderr, "unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  if (horizon > 0) return bench_horizon(horizon, repeats, slsqp_every);
  std::mt19937 rng(seed);
  std::vector<std::vector<qp::Problem>> problems;
  std::string source;
  if (recorded) {
    const sim::Scene scene = sim::Scene::load(sim::default_scene_path());
    for (const char* goal : {"[0.628,0.385]", "[0.471,-0.443]"})
      for (const char* k : {"500", "1000", "2000"}) {
        const std::string sk = k;
        const experiment::Config config = experiment::parse_config(
            "", "<bench>",
            {std::string("protocol.goal=") + goal, "paddles[0].stiffness=" + sk, "paddles[1].stiffness=" + sk});
        std::vector<qp::Problem> sequence;
        experiment::run_trial(scene, config, experiment::TrialHooks{&sequence, nullptr});
        problems.push_back(std::move(sequence));
      }
    source = "recorded from 6 MuJoCo trials (Goals 1 and 2 at 500, 1000, 2000 N/m)";
  }
  for (int s = 0; !recorded && s < sequences; ++s) {
    testing::MpcState state = testing::random_mpc_state(rng, true);
    std::vector<qp::Problem> sequence;
    for (int k = 0; k < steps; ++k) {
      sequence.push_back(testing::build_mpc_qp(state));
      testing::drift(rng, state);
    }
    problems.push_back(std::move(sequence));
  }

  qp::ActiveSetSolver solver;
  qp::NloptSolver nlopt;
  qp::Result result;
  Series cold, warm, slsqp;
  const double overhead = timer_overhead();
  const int nlopt_repeats = std::max(1, repeats / 20);
  std::size_t total = 0;
  for (const auto& sq : problems) total += sq.size();
  // Reserved so that no reallocation lands between two timed solves.
  for (Series* s : {&cold, &warm}) s->solves.reserve(total * repeats);
  slsqp.solves.reserve(total * nlopt_repeats);
  for (const auto& sequence : problems) {
    qp::ActiveSet previous;
    bool have_previous = false;
    for (const qp::Problem& p : sequence) {
      const testing::ReferenceSolution ref = testing::brute_force_qp(p);
      time_solves(cold, repeats, overhead, [&] { solver.solve(p, result, nullptr); });
      record(cold, result, ref);
      const qp::ActiveSet guess = previous;
      time_solves(warm, repeats, overhead, [&] { solver.solve(p, result, have_previous ? &guess : nullptr); });
      record(warm, result, ref);
      if (result.status == qp::Status::optimal) {
        previous = result.active;
        have_previous = true;
      }
      time_solves(slsqp, nlopt_repeats, overhead, [&] { nlopt.solve(p, result, nullptr); });
      record(slsqp, result, ref);
    }
  }
  if (!recorded)
    source = std::to_string(sequences) + " synthetic sequences x " + std::to_string(steps) + " steps";
  std::printf("%zu Fig. 2 QPs (n = 4, paper weights), %s, %d repeats per QP (SLSQP %d)\n", total, source.c_str(),
              repeats, nlopt_repeats);
  std::printf("%-22s %9s %9s %9s %9s %8s %10s %10s %12s\n", "solver", "solve_med", "solve_p99", "batch_med",
              "batch_p99", "optimal", "infeasible", "disagreed", "worst_err_x");
  print("active_set cold", cold);
  print("active_set warm", warm);
  print("nlopt slsqp (scaled)", slsqp);
  std::printf("speed-up of active_set over SLSQP (solve_med): cold %.1fx, warm %.1fx\n",
              quantile(slsqp.solves, 0.5) / quantile(cold.solves, 0.5),
              quantile(slsqp.solves, 0.5) / quantile(warm.solves, 0.5));
  std::printf("(times in us. solve_*: each solve timed alone, median / p99 over every solve of every QP, less\n"
              " the empty timed region's median of %.1f ns; batch_*: per QP one timed loop of its repeats divided\n"
              " by their number, median / p99 over the %zu QPs, the figures printed before as median_us / p99_us)\n",
              overhead * 1e9, total);
  std::printf("(disagreed: status differs from the exact reference; worst_err_x: relative to max(1e-3, |x_ref|))\n");
  return 0;
}
