#include "cvtmesh/engine/descent.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <deque>

#include "cvtmesh/engine/tolerances.hpp"

namespace cvtmesh {

namespace {

using Vector = Eigen::VectorXd;

Vector flatten(const std::vector<Vec3>& v) {
  Vector x(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) x.segment<3>(3 * i) = v[i];
  return x;
}

std::vector<Vec3> unflatten(const Vector& x) {
  std::vector<Vec3> v(x.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = x.segment<3>(3 * i);
  return v;
}

double max_block_norm(const Vector& d) {
  double m = 0;
  for (Eigen::Index i = 0; i < d.size() / 3; ++i) m = std::max(m, d.segment<3>(3 * i).norm());
  return m;
}

// Inverse of the eq. (6) blocks; vanished or near-singular cells borrow the
// mean curvature so that every seed gets a sensible scale.
std::vector<Mat3> inverse_blocks(const Evaluation& ev) {
  const std::size_t n = ev.cell.size();
  double mean_trace = 0;
  int counted = 0;
  for (const auto& c : ev.cell)
    if (c.volume > 0) mean_trace += c.hessian.trace(), ++counted;
  mean_trace = counted ? mean_trace / counted : 1.0;
  if (!(mean_trace > 0)) mean_trace = 1.0;
  std::vector<Mat3> inv(n);
  for (std::size_t i = 0; i < n; ++i) {
    Mat3 H = ev.cell[i].hessian;
    const double tr = H.trace();
    if (!(tr > tol::hessian_floor_rel * mean_trace)) H = Mat3::Identity() * (mean_trace / 3);
    H += Mat3::Identity() * (tol::hessian_floor_rel * H.trace());
    inv[i] = H.inverse();
  }
  return inv;
}

Vector apply_blocks(const std::vector<Mat3>& inv, const Vector& q) {
  Vector r(q.size());
  for (std::size_t i = 0; i < inv.size(); ++i) r.segment<3>(3 * i) = inv[i] * q.segment<3>(3 * i);
  return r;
}

double gradient_norm(const Vector& g) { return g.norm(); }

// A trust region per seed: no block of the direction is longer than its
// cell's size V^(1/3) (the mean size for vanished cells), so that with steps
// alpha <= 2 no seed jumps far beyond its neighbours, out of the region, or
// off the diagram, where its cell would vanish and nothing would pull it back.
// The same per seed for the region's bounding box: x_i + alpha d_i stays in it
// for every alpha <= 2 (a seed outside may only move back).
void clip_to_box(Vector& d, const Vector& x, const Box& bounds) {
  for (Eigen::Index i = 0; i < d.size() / 3; ++i) {
    double t = 2;
    for (int k = 0; k < 3; ++k) {
      const double dk = d[3 * i + k], xk = x[3 * i + k];
      if (dk > 0) t = std::min(t, std::max(0.0, (bounds.hi[k] - xk) / dk));
      if (dk < 0) t = std::min(t, std::max(0.0, (bounds.lo[k] - xk) / dk));
    }
    if (t < 2) d.segment<3>(3 * i) *= 0.5 * t;
  }
}

// The same for balls: x_i + alpha d_i stays within its ball for alpha <= 2.
void clip_to_balls(Vector& d, const Vector& x, const Balls& balls) {
  for (Eigen::Index i = 0; i < d.size() / 3; ++i) {
    const Vec3 di = d.segment<3>(3 * i), e = x.segment<3>(3 * i) - balls.centre[i];
    const double a = di.squaredNorm(), b = e.dot(di), c = e.squaredNorm() - balls.radius[i] * balls.radius[i];
    if (a == 0) continue;
    // Largest t with |e + t d|^2 <= r^2: the larger root of a t^2 + 2 b t + c,
    // positive inside the ball, and for a seed on its sphere (c = 0 up to
    // rounding) that moves inwards (b < 0); none for one that moves outwards.
    const double t = std::max(0.0, (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a);
    if (t < 2) d.segment<3>(3 * i) *= 0.5 * t;
  }
}

void clip_to_cells(Vector& d, const Evaluation& ev) {
  double mean = 0;
  int counted = 0;
  for (const auto& c : ev.cell)
    if (c.volume > 0) mean += std::cbrt(c.volume), ++counted;
  mean = counted ? mean / counted : HUGE_VAL;
  for (std::size_t i = 0; i < ev.cell.size(); ++i) {
    const double r = ev.cell[i].volume > 0 ? std::cbrt(ev.cell[i].volume) : mean;
    const double len = d.segment<3>(3 * i).norm();
    if (len > r) d.segment<3>(3 * i) *= r / len;
  }
}

// Strong Wolfe line search. phi(alpha) evaluates at x + alpha d and returns the
// evaluation; the accepted one is returned in `accepted`. The first trial is
// alpha0; steps too short for the curvature test are doubled from there.
struct LineSearch {
  const Objective& objective;
  const Vector& x;
  const Vector& d;
  double f0, df0;
  double alpha0 = 1;
  int evaluations = 0;
  static constexpr double c1 = 1e-4, c2 = 0.9, alpha_max = 2;  // with clip_to_cells: two cell sizes at most

  struct Point {
    double alpha, f, df;
    Evaluation ev;
  };
  Point eval(double alpha) {
    ++evaluations;
    Point pt;
    pt.alpha = alpha;
    pt.ev = objective(unflatten(x + alpha * d));
    pt.f = pt.ev.energy;
    pt.df = flatten(pt.ev.gradient).dot(d);
    return pt;
  }
  bool armijo(const Point& p) const { return p.f <= f0 + c1 * p.alpha * df0; }
  bool curvature(const Point& p) const { return std::abs(p.df) <= -c2 * df0; }

  // Returns false when no step decreased the energy.
  bool run(Point& accepted) {
    Point prev{0, f0, df0, {}};
    double alpha = alpha0;
    for (int i = 0; i < 20; ++i) {
      Point cur = eval(alpha);
      if (!armijo(cur) || (i > 0 && cur.f >= prev.f)) return zoom(std::move(prev), std::move(cur), accepted);
      if (curvature(cur)) {
        accepted = std::move(cur);
        return true;
      }
      if (cur.df >= 0) return zoom(std::move(cur), std::move(prev), accepted);
      if (alpha >= alpha_max) {
        accepted = std::move(cur);
        return true;
      }
      prev = std::move(cur);
      alpha = std::min(2 * alpha, alpha_max);
    }
    accepted = std::move(prev);
    return accepted.alpha > 0;
  }

  // Algorithm 3.6: lo satisfies Armijo with the lowest value so far.
  bool zoom(Point lo, Point hi, Point& accepted) {
    for (int j = 0; j < 20; ++j) {
      // Cubic interpolation of (lo, hi), safeguarded into the middle 80%.
      const double a = lo.alpha, b = hi.alpha;
      const double d1 = lo.df + hi.df - 3 * (lo.f - hi.f) / (a - b);
      const double disc = d1 * d1 - lo.df * hi.df;
      double t = 0.5 * (a + b);
      if (disc >= 0) {
        const double d2 = std::copysign(std::sqrt(disc), b - a);
        const double denom = hi.df - lo.df + 2 * d2;
        if (denom != 0) t = b - (b - a) * (hi.df + d2 - d1) / denom;
      }
      const double lo_b = std::min(a, b) + 0.1 * std::abs(b - a), hi_b = std::max(a, b) - 0.1 * std::abs(b - a);
      if (!(t >= lo_b && t <= hi_b)) t = 0.5 * (a + b);
      Point cur = eval(t);
      if (!armijo(cur) || cur.f >= lo.f) {
        hi = std::move(cur);
      } else {
        if (curvature(cur)) {
          accepted = std::move(cur);
          return true;
        }
        if (cur.df * (hi.alpha - lo.alpha) >= 0) hi = std::move(lo);
        lo = std::move(cur);
      }
      if (std::abs(hi.alpha - lo.alpha) < 1e-12) break;
    }
    if (lo.alpha > 0) {
      accepted = std::move(lo);
      return true;
    }
    return false;
  }
};

// The stopping tests of SolverOptions, after each accepted iteration.
struct ConvergenceTest {
  const SolverOptions& options;
  double step_tolerance;
  double initial_gradient;
  std::vector<double> energy;  // at the stage's start, then after each iteration
  std::vector<double> displacement;  // after each iteration

  Criterion check(double e, double grad_norm, double step) {
    energy.push_back(e);
    displacement.push_back(step);
    if (energy_stalled(energy, options)) return Criterion::Energy;
    if (grad_norm <= options.gradient_tolerance * initial_gradient) return Criterion::Gradient;
    if (seeds_at_rest(displacement, options, step_tolerance)) return Criterion::Displacement;
    return Criterion::None;
  }
};

}  // namespace

bool seeds_at_rest(const std::vector<double>& displacement, const SolverOptions& options, double step_tolerance) {
  const std::size_t w = static_cast<std::size_t>(std::max(options.window, 1));
  if (displacement.size() < w) return false;
  return std::all_of(displacement.end() - static_cast<std::ptrdiff_t>(w), displacement.end(),
                     [step_tolerance](double d) { return d < step_tolerance; });
}

bool energy_stalled(const std::vector<double>& energy, const SolverOptions& options) {
  if (energy.empty()) return false;
  const std::size_t k = energy.size() - 1;
  const std::size_t w = std::max(static_cast<std::size_t>(options.window),
                                 static_cast<std::size_t>(std::ceil(options.window_fraction * static_cast<double>(k))));
  return k >= w && energy[k - w] - energy[k] <= static_cast<double>(w) * options.energy_tolerance * std::abs(energy[k]);
}

Objective full_objective(const Region& region, const CellEnergy& energy) {
  return [&region, &energy](const std::vector<Vec3>& seeds) { return evaluate(region, energy, seeds); };
}

StageResult descend(std::vector<Vec3>& seeds, const Objective& objective, const Box& bounds, int p,
                    const SolverOptions& options, double step_tolerance,
                    const std::function<bool(const IterationRecord&)>& record, const Balls* balls) {
  StageResult result;
  Vector x = flatten(seeds);
  Evaluation ev = objective(seeds);
  ++result.evaluations;
  result.initial_energy = ev.energy;
  Vector g = flatten(ev.gradient);
  std::vector<Mat3> h0 = inverse_blocks(ev);
  std::uint64_t h0_topology = ev.topology;
  std::deque<std::pair<Vector, Vector>> pairs;  // (s, y), newest last
  result.status = Termination::MaxIterations;
  ConvergenceTest test{options, step_tolerance, gradient_norm(g), {ev.energy}, {}};
  double last_decrease = 0;  // of the energy, by the last accepted step
  for (int it = 1; it <= options.max_iterations; ++it) {
    if (g.squaredNorm() == 0) {
      result.status = Termination::Converged;
      result.criterion = Criterion::Gradient;
      break;
    }
    // Two-loop recursion with the block preconditioner as H0.
    Vector q = g;
    std::vector<double> alpha(pairs.size());
    for (int k = static_cast<int>(pairs.size()) - 1; k >= 0; --k) {
      alpha[k] = pairs[k].first.dot(q) / pairs[k].second.dot(pairs[k].first);
      q -= alpha[k] * pairs[k].second;
    }
    Vector r = apply_blocks(h0, q);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const double beta = pairs[k].second.dot(r) / pairs[k].second.dot(pairs[k].first);
      r += (alpha[k] - beta) * pairs[k].first;
    }
    // The per-seed trust region, the box and the balls, in that order.
    auto constrain = [&](Vector& dir) {
      clip_to_cells(dir, ev);
      clip_to_box(dir, x, bounds);
      if (balls) clip_to_balls(dir, x, *balls);
    };
    Vector d = -r;
    constrain(d);
    double df0 = g.dot(d);
    if (!(df0 < 0)) {  // not a descent direction: fall back to the preconditioned gradient
      pairs.clear();
      d = -apply_blocks(h0, g);
      constrain(d);
      df0 = g.dot(d);
    }
    // The first trial step expects the previous iteration's decrease along a
    // quadratic (Nocedal and Wright, eq. 3.60), capped at the full step: the
    // block preconditioner does not scale the direction to the energy's
    // curvature, and a full step that overshoots costs an evaluation.
    const double alpha0 = last_decrease > 0 ? std::min(1.0, 1.01 * 2 * last_decrease / -df0) : 1.0;
    LineSearch ls{objective, x, d, ev.energy, df0, alpha0};
    LineSearch::Point accepted;
    const bool ok = ls.run(accepted);
    result.evaluations += ls.evaluations;
    if (!ok) {
      // Seeds that no step moves to a lower energy and that had come to rest
      // (the last step below the tolerance), or that their balls hold (the
      // constrained direction moves none of them by the tolerance), have
      // converged: in a merge the clipped steps shrink to nothing once the
      // seeds lie against their balls.
      const bool rested = !test.displacement.empty() && test.displacement.back() < step_tolerance;
      if (rested || LineSearch::alpha_max * max_block_norm(d) < step_tolerance) {
        result.status = Termination::Converged;
        result.criterion = Criterion::Displacement;
        break;
      }
      result.status = Termination::LineSearchFailed;
      break;
    }
    const Vector step = accepted.alpha * d;
    Vector g_new = flatten(accepted.ev.gradient);
    if (options.descent == Descent::LBFGS) {
      const Vector y = g_new - g;
      if (step.dot(y) > 1e-12 * step.norm() * y.norm()) {
        pairs.emplace_back(step, y);
        if (static_cast<int>(pairs.size()) > options.memory) pairs.pop_front();
      }
    }
    x += step;
    g = std::move(g_new);
    last_decrease = ev.energy - accepted.ev.energy;
    ev = std::move(accepted.ev);
    const bool refresh = ev.topology != h0_topology;
    if (refresh) {  // the preconditioner (eq. 6)
      h0 = inverse_blocks(ev);
      h0_topology = ev.topology;
    }
    ++result.iterations;
    const double disp = max_block_norm(step);
    if (!record({Stage::Descent, p, it, 0, ev.energy, gradient_norm(g), disp, refresh})) {
      result.status = Termination::Stopped;
      break;
    }
    result.criterion = test.check(ev.energy, gradient_norm(g), disp);
    if (result.criterion != Criterion::None) {
      result.status = Termination::Converged;
      break;
    }
  }
  result.final_energy = ev.energy;
  seeds = unflatten(x);
  return result;
}

StageResult lloyd(std::vector<Vec3>& seeds, const Region& region, const CellEnergy& dens,
                  const SolverOptions& options, double step_tolerance,
                  const std::function<bool(const IterationRecord&)>& record) {
  StageResult result;
  result.status = Termination::MaxIterations;
  ConvergenceTest test{options, step_tolerance, 0.0, {}, {}};  // no gradient test for Lloyd
  for (int it = 1; it <= options.lloyd_iterations; ++it) {
    const Evaluation ev = evaluate(region, dens, seeds);
    ++result.evaluations;
    double disp = 0, grad2 = 0;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const CellIntegrals& c = ev.cell[i];
      if (!(c.mass > 0)) continue;
      grad2 += (2 * (c.mass * seeds[i] - c.moment)).squaredNorm();  // eq. (4): 2 m_i (x_i - c_i)
      const Vec3 target = c.moment / c.mass;
      disp = std::max(disp, (target - seeds[i]).norm());
      seeds[i] = target;
    }
    ++result.iterations;
    if (!record({Stage::Lloyd, 2, it, 0, ev.energy, std::sqrt(grad2), disp})) {
      result.status = Termination::Stopped;
      break;
    }
    // ev is at the seeds before this step: its energy is the previous iterate's.
    if (it == 1) test.energy.push_back(ev.energy);
    else if ((result.criterion = test.check(ev.energy, HUGE_VAL, disp)) != Criterion::None) {
      result.status = Termination::Converged;
      break;
    }
  }
  return result;
}

}  // namespace cvtmesh
