// `fdcmac-bench cmac`: see bench_cmac.hpp. Method (docs/cmac.md, "Benchmark"):
// - inputs: a smooth, deterministic pseudo-trajectory of the 10 thesis signals at 1 ms (sinusoids
//   inside the SPEC §5 domains, shaped like the square task's joint motion), precomputed;
// - training: the ch. 3.4 rule toward the true M⁻¹ entries (C_M) and −M⁻¹V (C_F) of the thesis
//   arm, so the tables fill as in a run;
// - operation figures: the trajectory in batches of 64 steps, each batch timed phase by phase
//   (all activates, then all evaluates, then all updates); the step figure: the same work
//   interleaved per step, timed batch by batch too. Each figure is ns per control step summed
//   over both networks: the median over all batches of `repeats` runs.
#include "bench_cmac.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_timing.hpp"
#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac::bench {
namespace {

constexpr int kInputs = 10;
constexpr int kBatch = 64;
constexpr double kRate = 0.05;  // ch. 3.4 gain per step

struct Sample {
  std::array<double, kInputs> x;  // q1 q2 q̇1 q̇2 q1d q2d q̇1d q̇2d q̈1d q̈2d (SPEC §5 order)
  std::array<double, 3> target_m;  // m11 m12 m22 of M⁻¹(q2)
  std::array<double, 2> target_f;  // −M⁻¹V(q, q̇)
};

// Thesis arm (Table 4.2): m1 = m2 = 0.6 kg, L1 = L2 = 1 m.
void arm_targets(double q2, double qd1, double qd2, Sample& s) {
  const double p1 = 1.2, p2 = 0.6, p3 = 0.6;
  const double c2 = std::cos(q2);
  const double a = p1 + p2 + 2 * p3 * c2, b = p2 + p3 * c2, d = p2;
  const double det = a * d - b * b;
  const double i11 = d / det, i12 = -b / det, i22 = a / det;
  const double h = -p3 * std::sin(q2);
  const double v1 = h * qd2 * qd1 + (h * qd1 + h * qd2) * qd2;
  const double v2 = -h * qd1 * qd1;
  s.target_m = {i11, i12, i22};
  s.target_f = {-(i11 * v1 + i12 * v2), -(i12 * v1 + i22 * v2)};
}

// Independent uniform points in the SPEC §5 domains (seeded, deterministic).
std::vector<Sample> random_samples(int steps) {
  std::vector<Sample> out(static_cast<std::size_t>(steps));
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Sample& s : out) {
    for (int i = 0; i < kInputs; ++i) {
      const double u = unit(rng);
      const bool q1 = i == 0 || i == 4, q2 = i == 1 || i == 5;
      s.x[static_cast<std::size_t>(i)] = q1 ? kPi * u : q2 ? -kPi * u : 2 * u - 1;
    }
    arm_targets(s.x[1], s.x[2], s.x[3], s);
  }
  return out;
}

std::vector<Sample> trajectory(int steps) {
  std::vector<Sample> out(static_cast<std::size_t>(steps));
  const double w1 = 2 * kPi / 3.0, w2 = 2 * kPi / 4.0;  // one square side is 3 s
  for (int k = 0; k < steps; ++k) {
    const double t = 1e-3 * k;
    Sample& s = out[static_cast<std::size_t>(k)];
    const double q1d = 1.3 + 0.2 * std::sin(w1 * t), q2d = -1.7 + 0.25 * std::sin(w2 * t + 0.5);
    const double v1d = 0.2 * w1 * std::cos(w1 * t), v2d = 0.25 * w2 * std::cos(w2 * t + 0.5);
    const double a1d = -0.2 * w1 * w1 * std::sin(w1 * t);
    const double a2d = -0.25 * w2 * w2 * std::sin(w2 * t + 0.5);
    const double e1 = 0.02 * std::sin(0.9 * t + 1.0), e2 = 0.015 * std::cos(1.7 * t);
    const double de1 = 0.018 * std::cos(0.9 * t + 1.0), de2 = -0.0255 * std::sin(1.7 * t);
    s.x = {q1d + e1, q2d + e2, v1d + de1, v2d + de2, q1d, q2d, v1d, v2d, a1d, a2d};
    arm_targets(s.x[1], s.x[2], s.x[3], s);
  }
  return out;
}

CmacParams thesis_params(int outputs, int layers, std::size_t table, int cells) {
  CmacParams p;
  const double pi = kPi;
  const std::array<std::array<double, 2>, kInputs> dom{{{0, pi}, {-pi, 0}, {-1, 1}, {-1, 1},
                                                        {0, pi}, {-pi, 0}, {-1, 1}, {-1, 1},
                                                        {-1, 1}, {-1, 1}}};
  for (const auto& d : dom) p.inputs.push_back({d[0], d[1], cells});
  p.outputs = outputs;
  p.layers = layers;
  p.table_size = table;
  p.hashed = true;
  return p;
}

struct Figures {
  double activate, evaluate, update, step;  // medians over batches
  double step_shared;                        // step with C_M's activation serving C_F too
  double step_run_mean;                      // median over runs of a run's mean step
  CmacStatistics stats_m;
};

struct Pair {
  Cmac m, f;
  Pair(int layers, std::size_t table, int cells)
      : m(thesis_params(3, layers, table, cells)), f(thesis_params(2, layers, table, cells)) {
    m.set_constant_output(0, 1.0);  // Ĉ_M = I (SPEC §5)
    m.set_constant_output(2, 1.0);
  }
};

inline void learn(Cmac& net, const CmacActivation& a, const double* y, const double* target,
                  int outputs) {
  double d[kCmacMaxOutputs];
  for (int j = 0; j < outputs; ++j) d[j] = kRate * (target[j] - y[j]);
  net.update(a, d);
}

// Batches of kBatch steps are the timing unit: a batch takes ~10 µs, far shorter than a
// scheduler time slice, so on a shared machine most batches run undisturbed and the median
// over batches is a stable figure of an undisturbed step.

// One run of interleaved full steps; appends ns per step of each batch to `step`, returns the
// run's mean ns per step. `shared`: C_F uses C_M's activation (the two have the same addressing,
// as in ForwardCmac with the default networks), so there is one activate per step.
double run_steps(Pair& p, const std::vector<Sample>& traj, std::vector<double>& step,
                 bool shared = false) {
  CmacActivation am, af;
  double ym[3], yf[2];
  double total = 0;
  for (std::size_t start = 0; start < traj.size(); start += kBatch) {
    const std::size_t count = std::min<std::size_t>(kBatch, traj.size() - start);
    const Sample* s = traj.data() + start;
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < count; ++k) {
      p.m.activate(s[k].x.data(), am);
      p.m.evaluate(am, ym);
      learn(p.m, am, ym, s[k].target_m.data(), 3);
      if (!shared) p.f.activate(s[k].x.data(), af);
      const CmacActivation& a = shared ? am : af;
      p.f.evaluate(a, yf);
      learn(p.f, a, yf, s[k].target_f.data(), 2);
    }
    const auto t1 = Clock::now();
    keep(ym);
    keep(yf);
    total += elapsed_ns(t0, t1);
    step.push_back(elapsed_ns(t0, t1) / static_cast<double>(count));
  }
  return total / static_cast<double>(traj.size());
}

// One run timed phase by phase: per batch, all activates, then all evaluates, then all
// updates; appends ns per step of each batch and phase.
void run_phases(Pair& p, const std::vector<Sample>& traj, std::vector<CmacActivation>& am,
                std::vector<CmacActivation>& af, std::vector<double>& act,
                std::vector<double>& eval, std::vector<double>& upd) {
  std::array<std::array<double, 3>, kBatch> ym;
  std::array<std::array<double, 2>, kBatch> yf;
  for (std::size_t start = 0; start < traj.size(); start += kBatch) {
    const std::size_t count = std::min<std::size_t>(kBatch, traj.size() - start);
    const Sample* s = traj.data() + start;
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < count; ++k) {
      p.m.activate(s[k].x.data(), am[k]);
      p.f.activate(s[k].x.data(), af[k]);
    }
    const auto t1 = Clock::now();
    for (std::size_t k = 0; k < count; ++k) {
      p.m.evaluate(am[k], ym[k].data());
      p.f.evaluate(af[k], yf[k].data());
    }
    keep(ym);
    keep(yf);
    const auto t2 = Clock::now();
    for (std::size_t k = 0; k < count; ++k) {
      learn(p.m, am[k], ym[k].data(), s[k].target_m.data(), 3);
      learn(p.f, af[k], yf[k].data(), s[k].target_f.data(), 2);
    }
    const auto t3 = Clock::now();
    const auto n = static_cast<double>(count);
    act.push_back(elapsed_ns(t0, t1) / n);
    eval.push_back(elapsed_ns(t1, t2) / n);
    upd.push_back(elapsed_ns(t2, t3) / n);
  }
}

Figures measure(int layers, std::size_t table, const CmacBenchOptions& o,
                const std::vector<Sample>& traj) {
  Pair p(layers, table, o.cells);
  std::vector<CmacActivation> am(kBatch), af(kBatch);
  std::vector<double> act, eval, upd, step, step_shared, run_means;
  run_steps(p, traj, step);  // warm-up: page in the tables, fill the touched rows
  step.clear();
  for (int r = 0; r < o.repeats; ++r) {
    run_phases(p, traj, am, af, act, eval, upd);
    run_means.push_back(run_steps(p, traj, step));
    run_steps(p, traj, step_shared, true);
  }
  // Distinct cells: the shared runs revisit the same trajectory, so these counts are unchanged.
  const CmacStatistics stats_m = p.m.statistics();
  return {median(act), median(eval), median(upd), median(step), median(step_shared),
          median(run_means), stats_m};
}

}  // namespace

CLI::App* add_cmac_bench(CLI::App& app, CmacBenchOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "cmac", "ns per control step of the thesis networks C_M (10→3) and C_F (10→2)");
  sub->add_option("--layers", o.layers, "layer counts Q to measure (e.g. 8,16,32)")
      ->delimiter(',')
      ->check(CLI::Range(1, kCmacMaxLayers))
      ->capture_default_str();
  sub->add_option("--tables", o.tables, "hashed table sizes in rows (e.g. 4096,65536)")
      ->delimiter(',')
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24))
      ->capture_default_str();
  sub->add_option("--cells", o.cells, "cells per layer on every input")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  sub->add_option("--steps", o.steps, "control steps (1 ms) per run")
      ->check(CLI::Range(kBatch, 10000000))
      ->capture_default_str();
  sub->add_option("--repeats", o.repeats, "runs per case (median reported)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  sub->add_flag("--random-inputs", o.random_inputs,
                "independent uniform inputs instead of the smooth trajectory (no locality)");
  sub->add_flag("--machine", o.machine,
                "print `case=<activate|evaluate|update|step|step_shared> layers=<Q> table=<rows> ns=<median>`");
  return sub;
}

int run_cmac_bench(const CmacBenchOptions& o) {
  try {
    const std::vector<Sample> traj =
        o.random_inputs ? random_samples(o.steps) : trajectory(o.steps);
    if (!o.machine) {
      fmt::print("fdcmac-bench cmac: C_M 10→3 + C_F 10→2, {} cells per layer and input, "
                 "{} steps per run ({} inputs), median of {} runs\n",
                 o.cells, o.steps, o.random_inputs ? "independent random" : "smooth trajectory",
                 o.repeats);
      fmt::print("ns per control step, both networks together (step = activate + evaluate + "
                 "update of both, interleaved);\nmedian over {}-step batches of all runs; "
                 "run mean = median over runs of the whole-run mean step; shared = step with one "
                 "activation serving both\n\n",
                 kBatch);
      fmt::print("{:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}   {:>11} {:>11}\n", "layers",
                 "table", "activate", "evaluate", "update", "step", "run mean", "shared",
                 "C_M touched", "collisions");
    }
    for (int q : o.layers) {
      for (std::size_t t : o.tables) {
        const Figures f = measure(q, t, o, traj);
        if (o.machine) {
          const std::array<std::pair<const char*, double>, 5> cases{
              {{"activate", f.activate}, {"evaluate", f.evaluate}, {"update", f.update},
               {"step", f.step}, {"step_shared", f.step_shared}}};
          for (const auto& [name, ns] : cases)
            fmt::print("case={} layers={} table={} ns={:.1f}\n", name, q, t, ns);
        } else {
          fmt::print("{:>6} {:>9} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f}   {:>11} {:>10}{}\n",
                     q, t, f.activate, f.evaluate, f.update, f.step, f.step_run_mean, f.step_shared,
                     f.stats_m.touched_rows, f.stats_m.collisions,
                     f.stats_m.collisions_saturated ? "+" : "");
        }
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "fdcmac-bench cmac: {}\n", e.what());
    return 2;
  }
}

}  // namespace fdcmac::bench
