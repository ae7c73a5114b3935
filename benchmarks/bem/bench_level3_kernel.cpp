// SPDX-License-Identifier: Apache-2.0
// Where the level-3 memory coefficients' time goes (issue 6, Cost): the inner loop of
// bem::BodyNonlinearSolver::step (one current point against the past panels of every earlier step,
// the tabulated transient kernel at lag (M − m) Δt and horizontal offset shifted by U lag) timed on
// its real arguments, then its parts one at a time on the same arguments:
//   loop      the solver's loop as it was (std::hypot, TransientKernelTable::evaluate: Gf, Gf_t,
//             ∂Gf_t/∂R, ∂Gf_t/∂Z), with evaluate_memory (no Gf, no hypot), and as it is now
//             (evaluate_memory_batch over each past surface: the same values);
//   geometry  the loop with the kernel replaced by a constant (offsets, hypot, the sums);
//   kernel    TransientKernelTable::kernel(μ, β) alone on the loop's (μ, β), split by region:
//             near patch (β < 10), far patch algebraic only, far patch with the oscillatory part;
//   exact     green::transient_green (the accurate evaluator) on a subsample.
// Arguments: the Wigley hull (Singh & Sen 2007 eq. 22, L 100 m) on 16 × 4 panels per side at rest,
// every past surface the same mesh, lags 1..M steps of Δt = 0.2 s, U = 0.2 √(gL) (Fn 0.2) or 0.
// Manual timing, one thread. Run: build/release/benchmarks/bem/bench_level3_kernel [steps] [Fn]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/transient.hpp>
#include <seakeep/green/transient_table.hpp>

using namespace seakeep;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

volatile double sink = 0.0;

template <class F>
double best_of(int reps, F&& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto a = Clock::now();
    f();
    best = std::min(best, seconds(a, Clock::now()));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 300;
  const double fn = argc > 2 ? std::atof(argv[2]) : 0.2;
  const double g = default_gravity, dt = 0.2, length = 100.0;
  const double speed = fn * std::sqrt(g * length);
  const geometry::WigleyHull hull;
  geometry::PanelisationOptions opt;
  opt.panels_length = 16;
  opt.panels_girth = 4;
  const bem::BemPanels panels = bem::prepare_panels(geometry::panelise_wetted(hull, opt));
  const Index n = panels.size();
  const green::TransientKernelTable table;
  Eigen::VectorXd strength = Eigen::VectorXd::LinSpaced(n, 0.5, 1.5);

  // The solver's loop for one step M = steps with every current point (one thread).
  std::vector<double> rs(static_cast<std::size_t>(n)), zs(rs), gt(rs), gr(rs), gz(rs);
  const auto loop = [&](int variant) {
    double total = 0.0;
    for (Index i = 0; i < n; ++i) {
      const Vec3 p = panels.collocation.row(i).transpose();
      const Vec3 ni = panels.normals.row(i).transpose();
      double sum_n = 0.0, sum_p = 0.0, sum_x = 0.0;
      for (int m = 0; m < steps; ++m) {
        const double lag = (steps - m) * dt;
        const double shift = speed * lag;
        if (variant == 4) {  // the whole past surface through evaluate_memory_batch (as the solver now does)
          for (Index k = 0; k < n; ++k) {
            const double dx = p.x() - panels.collocation(k, 0) + shift, dy = p.y() - panels.collocation(k, 1);
            rs[static_cast<std::size_t>(k)] = std::sqrt(dx * dx + dy * dy);
            zs[static_cast<std::size_t>(k)] = p.z() + panels.collocation(k, 2);
          }
          table.evaluate_memory_batch(rs.data(), zs.data(), rs.size(), lag, g, gt.data(), gr.data(), gz.data());
          for (Index k = 0; k < n; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            const double dx = p.x() - panels.collocation(k, 0) + shift, dy = p.y() - panels.collocation(k, 1);
            const double r = rs[kk], q = strength[k];
            const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
            sum_n += q * (gr[kk] * dr_dn + gz[kk] * ni.z());
            sum_p += q * gt[kk];
            if (r > 0.0) sum_x += q * gr[kk] * dx / r;
          }
          continue;
        }
        for (Index k = 0; k < n; ++k) {
          const double dx = p.x() - panels.collocation(k, 0) + shift, dy = p.y() - panels.collocation(k, 1);
          const double z = p.z() + panels.collocation(k, 2);
          const double q = strength[k];
          if (variant == 0) {  // as it was
            const double r = std::hypot(dx, dy);
            const green::TransientGreen kern = table.evaluate(r, z, lag, g);
            const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
            sum_n += q * (kern.dGft_dR * dr_dn + kern.dGft_dZ * ni.z());
            sum_p += q * kern.Gf_t;
            if (r > 0.0) sum_x += q * kern.dGft_dR * dx / r;
          } else if (variant == 1) {  // point by point with evaluate_memory
            const double r = std::sqrt(dx * dx + dy * dy);
            const green::TransientGreen kern = table.evaluate_memory(r, z, lag, g);
            const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
            sum_n += q * (kern.dGft_dR * dr_dn + kern.dGft_dZ * ni.z());
            sum_p += q * kern.Gf_t;
            if (r > 0.0) sum_x += q * kern.dGft_dR * dx / r;
          } else if (variant == 2) {  // the loop without a kernel
            const double r = std::hypot(dx, dy);
            const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
            sum_n += q * (r * dr_dn + z * ni.z());
            sum_p += q * z;
            if (r > 0.0) sum_x += q * dx / r;
          } else {  // old evaluate but std::sqrt for r (the hypot alone)
            const double r = std::sqrt(dx * dx + dy * dy);
            const green::TransientGreen kern = table.evaluate(r, z, lag, g);
            const double dr_dn = r > 0.0 ? (dx * ni.x() + dy * ni.y()) / r : 0.0;
            sum_n += q * (kern.dGft_dR * dr_dn + kern.dGft_dZ * ni.z());
            sum_p += q * kern.Gf_t;
            if (r > 0.0) sum_x += q * kern.dGft_dR * dx / r;
          }
        }
      }
      total += sum_n + sum_p + sum_x;
    }
    sink = total;
    return total;
  };
  const double evals = static_cast<double>(n) * n * steps;
  std::printf("Wigley 16 x 4 per side: %lld panels, %d past steps of dt %.2f s, U %.3f m/s: %.3g evaluations\n",
              static_cast<long long>(n), steps, dt, speed, evals);
  double ref = 0.0, now = 0.0;
  // Old and new interleaved, 7 pairs: the median of the pairwise ratios (the machine is shared).
  std::vector<double> ratios, olds, news;
  for (int r = 0; r < 7; ++r) {
    olds.push_back(best_of(1, [&] { ref = loop(0); }));
    news.push_back(best_of(1, [&] { now = loop(1); }));
    ratios.push_back(olds.back() / news.back());
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double t_old = median(olds), t_new = median(news);
  std::printf("old/new ratio: median of 7 interleaved pairs %.3f (min %.3f, max %.3f); %s\n", median(ratios),
              *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()),
              table.uses_avx2() ? "AVX2 near patches" : "SSE2 only");
  // evaluate_memory point by point against evaluate_memory_batch, 7 interleaved pairs.
  double batched = 0.0;
  std::vector<double> batch_ratios, batch_times;
  for (int r = 0; r < 7; ++r) {
    const double one = best_of(1, [&] { now = loop(1); });
    batch_times.push_back(best_of(1, [&] { batched = loop(4); }));
    batch_ratios.push_back(one / batch_times.back());
  }
  std::printf("evaluate_memory/evaluate_memory_batch ratio: median of 7 interleaved pairs %.3f (min %.3f, max %.3f); "
              "sums %s\n",
              median(batch_ratios), *std::min_element(batch_ratios.begin(), batch_ratios.end()),
              *std::max_element(batch_ratios.begin(), batch_ratios.end()),
              batched == now ? "bit-identical" : "DIFFER");
  std::printf("loop through evaluate_memory_batch        %7.1f ns/eval\n", 1e9 * median(batch_times) / evals);
  const double t_geo = best_of(3, [&] { loop(2); });
  const double t_sqrt = best_of(3, [&] { loop(3); });
  std::printf("loop as it was (hypot, evaluate)          %7.1f ns/eval\n", 1e9 * t_old / evals);
  std::printf("loop with sqrt for hypot (evaluate)       %7.1f ns/eval\n", 1e9 * t_sqrt / evals);
  std::printf("loop with evaluate_memory (sqrt)          %7.1f ns/eval  ratio of medians %.3f, sums differ by %.2e (rel)\n",
              1e9 * t_new / evals, t_old / t_new, std::fabs(now - ref) / std::fabs(ref));
  std::printf("loop without a kernel (geometry, sums)    %7.1f ns/eval\n", 1e9 * t_geo / evals);

  // The kernel alone on the loop's (μ, β), by region.
  std::vector<double> mu_near, b_near, mu_alg, b_alg, mu_osc, b_osc;
  for (Index i = 0; i < n; ++i) {
    for (int m = 0; m < steps; ++m) {
      const double lag = (steps - m) * dt;
      for (Index k = 0; k < n; ++k) {
        const double dx = panels.collocation(i, 0) - panels.collocation(k, 0) + speed * lag;
        const double dy = panels.collocation(i, 1) - panels.collocation(k, 1);
        const double z = panels.collocation(i, 2) + panels.collocation(k, 2);
        const double r0 = std::sqrt(dx * dx + dy * dy + z * z);
        const double mu = std::fmin(1.0, -z / r0), s = std::sqrt((1 - mu) * (1 + mu));
        const double beta = lag * std::sqrt(g / r0), lambda = 0.25 * beta * beta;
        if (beta < green::TransientKernelTable::small_beta_max) {
          mu_near.push_back(mu), b_near.push_back(beta);
        } else if (lambda * mu < green::TransientKernelTable::osc_cutoff && 2.0 * lambda * s >= 0.0) {
          mu_osc.push_back(mu), b_osc.push_back(beta);
        } else {
          mu_alg.push_back(mu), b_alg.push_back(beta);
        }
      }
    }
  }
  const auto time_kernel = [&](const std::vector<double>& mu, const std::vector<double>& beta) {
    if (mu.empty()) return 0.0;
    const double t = best_of(3, [&] {
      double acc = 0.0;
      for (std::size_t j = 0; j < mu.size(); ++j) {
        const green::TransientKernel k = table.kernel(mu[j], beta[j]);
        acc += k.F + k.F_R + k.F_Z + k.H;
      }
      sink = acc;
    });
    return 1e9 * t / static_cast<double>(mu.size());
  };
  const double total = static_cast<double>(mu_near.size() + mu_alg.size() + mu_osc.size());
  std::printf("kernel(mu, beta) alone, by region (share of the loop's evaluations, ns each):\n");
  std::printf("  near patch, beta < 10              %5.1f %%  %6.1f ns\n", 100.0 * mu_near.size() / total,
              time_kernel(mu_near, b_near));
  std::printf("  far patch, algebraic part only     %5.1f %%  %6.1f ns\n", 100.0 * mu_alg.size() / total,
              time_kernel(mu_alg, b_alg));
  std::printf("  far patch, with oscillatory part   %5.1f %%  %6.1f ns (flagged patches only take it)\n",
              100.0 * mu_osc.size() / total, time_kernel(mu_osc, b_osc));
  // The accurate evaluator on every 97th argument.
  {
    std::vector<double> r, z, t;
    int c = 0;
    for (Index i = 0; i < n; ++i)
      for (int m = 0; m < steps; ++m)
        for (Index k = 0; k < n; ++k)
          if (++c % 97 == 0) {
            const double lag = (steps - m) * dt;
            const double dx = panels.collocation(i, 0) - panels.collocation(k, 0) + speed * lag;
            r.push_back(std::hypot(dx, panels.collocation(i, 1) - panels.collocation(k, 1)));
            z.push_back(panels.collocation(i, 2) + panels.collocation(k, 2));
            t.push_back(lag);
          }
    const double te = best_of(1, [&] {
      double acc = 0.0;
      for (std::size_t j = 0; j < r.size(); ++j) acc += green::transient_green(r[j], z[j], t[j], g).Gf_t;
      sink = acc;
    });
    const double tt = best_of(3, [&] {
      double acc = 0.0;
      for (std::size_t j = 0; j < r.size(); ++j) acc += table.evaluate(r[j], z[j], t[j], g).Gf_t;
      sink = acc;
    });
    std::printf("exact evaluator green::transient_green   %7.1f ns/eval (table.evaluate on the same: %.1f ns)\n",
                1e9 * te / static_cast<double>(r.size()), 1e9 * tt / static_cast<double>(r.size()));
  }
  // Decay of the memory coefficients with lag: the rms over current points of Σ_k a_k ∂Gf_t/∂n
  // (every past panel of unit strength density, centroid rule) and of Σ_k a_k Gf_t.
  std::printf("decay with lag (U %.3f m/s): lag s, rms_i |sum_k a_k dGft/dn_i|, rms_i |sum_k a_k Gft|, max |a_k dGft/dn|\n",
              speed);
  for (double lag : {0.2, 1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0}) {
    double s2n = 0.0, s2p = 0.0, worst = 0.0;
    for (Index i = 0; i < n; ++i) {
      double sn = 0.0, sp = 0.0;
      for (Index k = 0; k < n; ++k) {
        const double dx = panels.collocation(i, 0) - panels.collocation(k, 0) + speed * lag;
        const double dy = panels.collocation(i, 1) - panels.collocation(k, 1);
        const double z = panels.collocation(i, 2) + panels.collocation(k, 2);
        const double r = std::sqrt(dx * dx + dy * dy);
        const green::TransientGreen kern = table.evaluate_memory(r, z, lag, g);
        const double dr_dn = r > 0.0 ? (dx * panels.normals(i, 0) + dy * panels.normals(i, 1)) / r : 0.0;
        const double cn = panels.areas[k] * (kern.dGft_dR * dr_dn + kern.dGft_dZ * panels.normals(i, 2));
        sn += cn;
        sp += panels.areas[k] * kern.Gf_t;
        worst = std::max(worst, std::fabs(cn));
      }
      s2n += sn * sn;
      s2p += sp * sp;
    }
    std::printf("  %5.1f %12.4e %12.4e %12.4e\n", lag, std::sqrt(s2n / n), std::sqrt(s2p / n), worst);
  }
  return 0;
}
