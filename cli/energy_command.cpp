// cvtmesh energy: the energy and gradient of given seeds, as the solver sees them.
#include <cstdio>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "field_options.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/ovt.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/io/seeds_io.hpp"

namespace cvtmesh::cli {

namespace {

struct EnergyArgs {
  std::string domain = "box", field = "iso", normalise = "max", sampling = "auto", method = "exact", seeds_in,
              gradient_out, energy = "lp-cvt", function;
  int p = 2, threads = 0;
};

int energy(const EnergyArgs& a, const CLI::App& cmd) {
  const bool ovt = ovt_energy(a.energy, a.function);
  const LpFieldOptions lp = lp_field_options(ovt, a.normalise, a.sampling, cmd);
  const Domain domain = load_domain(a.domain);
  Field field = lp_field(ovt, a.field, lp, domain);
  SolverOptions check;
  check.p = a.p;
  check.validate();
  if (ovt && a.p != 2) throw InputError("the ovt energy has no power p: --p must be 2 (got " + std::to_string(a.p) + ")");
  const std::optional<ConvexFunction> function =
      ovt ? std::optional<ConvexFunction>(make_convex_function(a.function, domain)) : std::nullopt;
  if (function) check_convexity(*function, domain);
  else validate_field(field, domain, a.p);
  const std::vector<Vec3> seeds = read_points(a.seeds_in);
  const Method method = parse_method(a.method);
  if (method == Method::Hierarchical)
    throw InputError("--method hierarchical: the energy at given seeds is the exact method's (use exact or levy-liu)");
  if (ovt && method != Method::Exact) throw InputError("the ovt energy runs with --method exact");
  const ThreadLimit limit(a.threads);
  const std::unique_ptr<EnergyModel> model =
      function ? std::unique_ptr<EnergyModel>(new OvtModel(*function))
      : method == Method::LevyLiu ? std::unique_ptr<EnergyModel>(new LevyLiuModel(field, domain))
                                  : std::unique_ptr<EnergyModel>(new LpModel(field));
  const Evaluation ev = evaluate(Region::voi(domain), *model->at(a.p, Derivatives::Total), seeds);
  if (!a.gradient_out.empty()) write_points(a.gradient_out, ev.gradient);
  std::printf("energy %.17g\n", ev.energy);
  return 0;
}

}  // namespace

Command add_energy_command(CLI::App& app) {
  auto args = std::make_shared<EnergyArgs>();
  EnergyArgs& ea = *args;
  CLI::App* energy_cmd = app.add_subcommand("energy", "evaluate f_CVT (or E_OVT) and its gradient at given seeds");
  energy_cmd->add_option("--domain", ea.domain, "as for run")->capture_default_str();
  energy_cmd->add_option("--field", ea.field, "as for run")->capture_default_str();
  energy_cmd->add_option("--normalise", ea.normalise, "as for run")->capture_default_str();
  energy_cmd->add_option("--field-sampling", ea.sampling, "as for run")->capture_default_str();
  energy_cmd->add_option("--p", ea.p, "the power p")->capture_default_str();
  energy_cmd->add_option("--energy", ea.energy, "lp-cvt | ovt (E_OVT of --function)")->capture_default_str();
  energy_cmd->add_option("--function", ea.function, "ovt: the convex function, as for run");
  energy_cmd->add_option("--method", ea.method, "exact (the continuous Lp-CVT energy) | levy-liu")->capture_default_str();
  energy_cmd->add_option("--seeds-in", ea.seeds_in, "seeds, one 'x y z' per line")->required();
  energy_cmd->add_option("--gradient-out", ea.gradient_out, "the gradient, one line per seed");
  energy_cmd->add_option("--threads", ea.threads, "worker threads (0 = all cores)");
  return {energy_cmd, [args, energy_cmd] { return energy(*args, *energy_cmd); }};
}

}  // namespace cvtmesh::cli
