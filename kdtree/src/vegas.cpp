#include "cvtmesh/kdtree/vegas.hpp"

#include <gsl/gsl_monte_vegas.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>

namespace cvtmesh {

namespace {
double call(double* x, size_t, void* params) {
  const auto& f = *static_cast<const std::function<double(const Vec3&)>*>(params);
  return f(Vec3(x[0], x[1], x[2]));
}
}  // namespace

Estimate vegas_integrate(const Box& box, const std::function<double(const Vec3&)>& f, int calls,
                         std::uint64_t seed) {
  double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()};
  double hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
  gsl_monte_function g{&call, 3, const_cast<std::function<double(const Vec3&)>*>(&f)};
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::unique_ptr<gsl_monte_vegas_state, void (*)(gsl_monte_vegas_state*)> state(gsl_monte_vegas_alloc(3),
                                                                                  gsl_monte_vegas_free);
  Estimate e;
  // Warm-up iterations adapt the grid; the following ones are accumulated
  // until their chi^2 per degree of freedom is consistent (GSL's recipe).
  gsl_monte_vegas_integrate(&g, lo, hi, 3, std::max(calls / 4, 100), rng.get(), state.get(), &e.value, &e.error);
  for (int it = 0; it < 5; ++it) {
    gsl_monte_vegas_integrate(&g, lo, hi, 3, calls, rng.get(), state.get(), &e.value, &e.error);
    if (std::abs(gsl_monte_vegas_chisq(state.get()) - 1.0) <= 0.5) break;
  }
  return e;
}

}  // namespace cvtmesh
