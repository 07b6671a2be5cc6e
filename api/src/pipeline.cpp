#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/ovt.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/engine/subdomain.hpp"
#include "cvtmesh/merge/density_falloff.hpp"
#include "cvtmesh/merge/hierarchy.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/conformity.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"
#include "hierarchical_seeds.hpp"
#include "memory_budget.hpp"
#include "ovt_refinement.hpp"

namespace cvtmesh {

namespace {

// sqrt(largest / smallest eigenvalue) of a cell's covariance: 1 for a ball-like cell.
double shape_ratio(const Mat3& covariance) {
  const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(covariance).eigenvalues();
  return ev.minCoeff() > 0 ? std::sqrt(ev.maxCoeff() / ev.minCoeff()) : INFINITY;
}

// What the report and the cell data keep of the final evaluation, per seed:
// its cell's energy, gradient norm and shape ratio (24 bytes a seed, where
// the evaluation holds about 260).
struct SeedSummary {
  double energy = 0;
  std::vector<double> cell_energy, grad_norm, shape;
  explicit SeedSummary(std::size_t n) : cell_energy(n), grad_norm(n), shape(n) {}
  /// Seed ids[j] from seed j of ev (all seeds when ids is null).
  void add(const Evaluation& ev, const std::vector<int>* ids) {
    energy += ev.energy;
    parallel_for(ev.cell.size(), [&](std::size_t j) {
      const std::size_t i = ids ? static_cast<std::size_t>((*ids)[j]) : j;
      cell_energy[i] = ev.cell[j].energy;
      grad_norm[i] = ev.gradient[j].norm();
      shape[i] = shape_ratio(ev.cell[j].covariance);
    });
  }
};

// The seeds moved by at most `amplitude` times the mean cell size, each
// coordinate uniformly (a generator of its own, seeded by the run's seed: the
// same seeds for any thread count).
std::vector<Vec3> perturbed(const std::vector<Vec3>& seeds, double amplitude, double volume, std::uint64_t seed) {
  const double h = amplitude * std::cbrt(volume / static_cast<double>(std::max<std::size_t>(1, seeds.size())));
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<Vec3> out = seeds;
  for (Vec3& x : out)
    for (int k = 0; k < 3; ++k) x[k] += h * (2 * std::ldexp(static_cast<double>(rng() >> 11), -53) - 1);
  return out;
}

}  // namespace

void Options::validate() const {
  if (!(hierarchical.min_volume >= 0) || hierarchical.min_volume >= 1) throw InputError("min volume must be in [0, 1)");
  if (!(clean.sliver_face >= 0 && clean.sliver_face <= 0.5))
    throw InputError("the sliver face threshold must be in [0, 0.5]");
  if (!(clean.tiny_edge >= 0 && clean.tiny_edge <= 0.5)) throw InputError("the tiny edge threshold must be in [0, 0.5]");
  if (!(clean.max_shift >= 0 && clean.max_shift <= 0.5)) throw InputError("the largest weld shift must be in [0, 0.5]");
  boundary.validate();
  if (boundary.max_skewness > 0 && (clean.sliver_face > 0 || clean.tiny_edge > 0))
    throw InputError("welding keeps points on planar boundary facets: it cannot be combined with merging boundary faces");
  SplitOptions split;
  split.max_depth = hierarchical.depth;
  split.leaf_seeds = hierarchical.leaf_seeds;
  split.validate();
  hierarchical.merge.validate();
  if (seeds < 1) throw InputError("the number of seeds must be at least 1 (got " + std::to_string(seeds) + ")");
  if (seeds > 50000000) throw InputError("the number of seeds " + std::to_string(seeds) + " exceeds 50,000,000");
  if (threads < 0) throw InputError("threads must be >= 0");
  if (ovt.max_seeds < 0 || ovt.max_seeds > 50000000)
    throw InputError("ovt refinement: the largest number of seeds must be in 0..50,000,000");
  if (!(time_limit >= 0) || !std::isfinite(time_limit)) throw InputError("the time limit must be >= 0 seconds");
  for (const Vec3& s : initial_seeds)
    if (!s.allFinite()) throw InputError("initial seeds must be finite");
  long long in_regions = 0;
  for (const auto& [region, n] : region_seeds) {
    if (n < 1)
      throw InputError("seeds per region: region " + std::to_string(region) + " needs at least 1 seed (got " +
                       std::to_string(n) + ")");
    in_regions += n;
  }
  if (in_regions > 50000000) throw InputError("seeds per region: " + std::to_string(in_regions) + " seeds exceed 50,000,000");
  if (!region_seeds.empty() && !initial_seeds.empty())
    throw InputError("initial seeds cannot be combined with seeds per region");
  try {
    solver.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

Statistics Statistics::of(const std::vector<double>& v) {
  Statistics s;
  if (v.empty()) return s;
  s.min = s.max = v[0];
  double sum = 0, sq = 0;
  for (double x : v) {
    sum += x;
    sq += x * x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / v.size();
  s.std = std::sqrt(std::max(0.0, sq / v.size() - s.mean * s.mean));
  return s;
}

namespace {

// One solve of the pipeline: the whole VOI, or one region of it (Test 3).
struct Part {
  const Domain* domain = nullptr;
  const EnergyModel* model = nullptr;
  int seeds = 0;
};

// The pipeline for one energy model: the seeds optimised by the method, the
// mesh of the model's diagram, the report. `sizes`: the Lp field whose
// density the first seeds are drawn from and whose seed density the
// hierarchy shares out (the field itself, or OVT's size_field); `shapes`: the
// Lp field of the cells' metric (hierarchical_seeds), null for OVT. `regions`:
// the VOI's regions, one part each, meshed region by region (else null, and
// one part: the whole VOI).
// The run's solver options with its time limit as a deadline from `start`
// and, if `progress`, its progress callback after every iteration.
SolverOptions timed_solver(const Options& options, std::chrono::steady_clock::time_point start, bool progress) {
  SolverOptions solver = options.solver;
  if (options.on_progress && progress)
    solver.on_iteration = [&options, start](const IterationRecord& r) {
      if (options.solver.on_iteration && !options.solver.on_iteration(r)) return false;
      Progress p;
      p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      p.energy = r.energy;
      p.iteration = &r;
      return options.on_progress(p);
    };
  if (options.time_limit > 0)
    solver.deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(options.time_limit));
  return solver;
}

Result run_pipeline(const Domain& domain, const std::vector<Part>& parts, const std::vector<SubDomain>* regions,
                    const Field& sizes, const Field* shapes, const WithFalloff& with_falloff, const Options& options) {
  const ThreadLimit limit(options.threads);
  const auto start = std::chrono::steady_clock::now();
  Options timed = options;
  const bool whole_voi = options.method != Method::Hierarchical;  // one solve over the VOI
  timed.solver = timed_solver(options, start, whole_voi);

  Result out;
  SolveResult solved;
  std::vector<int> seed_part;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Part& part = parts[k];
    Options po = timed;
    po.seeds = part.seeds;
    po.random_seed = options.random_seed + k;  // the whole VOI: the run's own seed
    const double offset = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<Vec3> seeds;
    if (whole_voi) {
      std::vector<Vec3> first = options.initial_seeds.empty()
                                    ? sample_seeds(*part.domain, sizes, part.seeds, po.random_seed)
                                    : options.initial_seeds;
      SolveResult s = optimise(std::move(first), Region::voi(*part.domain), *part.model, po.solver);
      seeds = std::move(s.seeds);
      for (IterationRecord& h : s.history) h.seconds += offset, solved.history.push_back(h);
      solved.stages.insert(solved.stages.end(), s.stages.begin(), s.stages.end());
      solved.iterations += s.iterations;
      solved.evaluations += s.evaluations;
      if (solved.status == Termination::Converged) solved.status = s.status;
      if (regions) out.report.regions.push_back({(*regions)[k].region, part.seeds, 0, s.iterations, 0, s.status});
    } else {
      Report pr;
      seeds = hierarchical_seeds(*part.domain, sizes, shapes, *part.model, with_falloff, po, pr);
      if (regions) {
        out.report.regions.push_back({(*regions)[k].region, static_cast<int>(seeds.size()), 0,
                                      pr.leaf_iterations + pr.merge_iterations + pr.polish_iterations, 0, pr.status});
        add_hierarchical(out.report, pr);
      } else {
        out.report = std::move(pr);
      }
    }
    out.seeds.insert(out.seeds.end(), seeds.begin(), seeds.end());
    seed_part.insert(seed_part.end(), seeds.size(), static_cast<int>(k));
  }
  std::vector<std::unique_ptr<CellEnergy>> final_energy;
  for (const Part& part : parts) final_energy.push_back(part.model->at(options.solver.p, Derivatives::Total, Moments::Second));
  SeedSummary final_seeds(0);
  MeshCheck check;
  auto build = [&] {
    final_seeds = SeedSummary(out.seeds.size());
    if (!regions) {
      const Region region = Region::voi(domain);
      final_seeds.add(evaluate(region, *final_energy[0], out.seeds), nullptr);
      out.mesh = build_mesh(region, out.seeds, options.boundary, final_energy[0]->power_sites(out.seeds));
    } else {
      // The energy is the sum of the regions' energies.
      for (std::size_t k = 0; k < parts.size(); ++k) {
        std::vector<int> ids;
        std::vector<Vec3> local;
        for (std::size_t i = 0; i < out.seeds.size(); ++i)
          if (seed_part[i] == static_cast<int>(k)) ids.push_back(static_cast<int>(i)), local.push_back(out.seeds[i]);
        const Evaluation e = evaluate(Region::voi(*parts[k].domain), *final_energy[k], local);
        out.report.regions[k].energy = e.energy;
        final_seeds.add(e, &ids);
      }
      out.mesh = build_mesh_by_region(*regions, out.seeds, seed_part, options.boundary);
      for (RegionSummary& r : out.report.regions) r.cells = 0;
      for (int c = 0; c < out.mesh.cell_count(); ++c) ++out.report.regions[seed_part[out.mesh.cell_seed[c]]].cells;
    }
    out.report.cleaning = clean_mesh(out.mesh, options.clean);
    check = check_mesh(out.mesh, domain.volume() + out.mesh.merge_volume);
  };
  build();
  // Seeds in degenerate position (as an optimised lattice leaves them: five or
  // more seeds nearly equidistant from a point, some coordinates equal by
  // symmetry) can give cells whose faces do not close up. As
  // the symbolic perturbations of Delaunay codes do, the seeds are then moved
  // off the degeneracy, by far less than a cell (1e-7 of one, then 1e-5), and
  // the mesh is that of the moved seeds; the report gives the amplitude.
  for (const double amplitude : {1e-7, 1e-5}) {
    if (check.valid) break;
    out.seeds = perturbed(out.seeds, amplitude, domain.volume(), options.random_seed);
    out.report.seed_perturbation = amplitude;
    build();
  }

  const int cells = out.mesh.cell_count();
  std::vector<double> ratio(cells);
  for (int c = 0; c < cells; ++c) ratio[c] = final_seeds.shape[out.mesh.cell_seed[c]];
  Quality quality;
  if (options.quality_report) {
    std::vector<double> seed_id(cells), reg(cells), energy(cells), grad(cells);
    for (int c = 0; c < cells; ++c) {
      const int i = out.mesh.cell_seed[c];
      seed_id[c] = i;
      reg[c] = out.mesh.cell_region[c];
      energy[c] = final_seeds.cell_energy[i];
      grad[c] = final_seeds.grad_norm[i];
    }
    out.cell_data = {{"seed_id", seed_id}, {"region", reg}, {"volume", check.cell_volume},
                     {"energy", energy}, {"shape_ratio", ratio}, {"grad_norm", grad}};
    quality = assess_quality(out.mesh, out.seeds);
    for (CellArray& a : quality.cell_data) out.cell_data.push_back(std::move(a));
  }

  Report& r = out.report;
  r.method = options.method;
  r.energy_model = parts[0].model->name();
  r.domain = domain.source();
  r.seeds = static_cast<int>(out.seeds.size());
  r.cells = cells;
  r.p = options.solver.p;
  r.threads = ThreadLimit::active();
  r.energy = final_seeds.energy;
  r.domain_volume = domain.volume();
  r.cells_volume = check.total_volume;
  r.merged_boundary_faces = out.mesh.merged_boundary_faces;
  r.merge_volume = out.mesh.merge_volume;
  r.merged_interface_faces = out.mesh.merged_interface_faces;
  r.valid = check.valid;
  r.problems = check.problems;
  r.iterations = solved.iterations + r.leaf_iterations + r.merge_iterations + r.polish_iterations;
  r.evaluations = solved.evaluations + r.leaf_evaluations + r.merge_evaluations + r.polish_evaluations + 1;
  if (whole_voi) {
    r.status = solved.status;
    r.stages = std::move(solved.stages);
  }
  r.grad_norm = Statistics::of(final_seeds.grad_norm);
  r.shape_ratio = Statistics::of(ratio);
  r.history = std::move(solved.history);
  r.quality = std::move(quality.stats);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

// The VOI's regions for Options::region_seeds, each with a seed count.
std::vector<SubDomain> region_parts(const Domain& domain, const Options& options) {
  const std::vector<int> ids = region_ids(domain);
  for (const auto& [region, n] : options.region_seeds)
    if (!std::binary_search(ids.begin(), ids.end(), region))
      throw InputError("seeds per region: the VOI has no region " + std::to_string(region));
  std::vector<SubDomain> parts;
  for (int region : ids) {
    if (!options.region_seeds.count(region))
      throw InputError("seeds per region: region " + std::to_string(region) + " of the VOI has no seed count");
    parts.push_back(subdomain(domain, region));
  }
  return parts;
}

}  // namespace

Result mesh(const Domain& domain, const Field& field, const Options& options) {
  options.validate();
  Options all = options;
  if (!options.region_seeds.empty()) {
    all.seeds = 0;
    for (const auto& [region, n] : options.region_seeds) all.seeds += n;
  }
  check_memory(domain, all);
  validate_field(field, domain, options.solver.p);
  auto model_in = [&](const Domain& d) {
    return options.method == Method::LevyLiu ? std::unique_ptr<EnergyModel>(new LevyLiuModel(field, d))
                                             : std::unique_ptr<EnergyModel>(new LpModel(field));
  };
  const WithFalloff with_falloff = [](const Field& falloff, const Field::Scalar&) {
    return std::make_unique<LpModel>(falloff);
  };
  if (options.region_seeds.empty()) {
    const std::unique_ptr<EnergyModel> model = model_in(domain);
    Result out = run_pipeline(domain, {Part{&domain, model.get(), options.seeds}}, nullptr, field, &field, with_falloff, options);
    out.report.field = field.name();
    out.report.normalisation = to_string(field.normalisation());
    out.report.field_sampling = to_string(field.resolved_sampling());
    return out;
  }
  const std::vector<SubDomain> regions = region_parts(domain, options);
  std::vector<std::unique_ptr<EnergyModel>> models;
  std::vector<Part> parts;
  for (const SubDomain& r : regions) {
    models.push_back(model_in(r.domain));
    parts.push_back({&r.domain, models.back().get(), options.region_seeds.at(r.region)});
  }
  Result out = run_pipeline(domain, parts, &regions, field, &field, with_falloff, options);
  out.report.field = field.name();
  out.report.normalisation = to_string(field.normalisation());
  out.report.field_sampling = to_string(field.resolved_sampling());
  return out;
}

Result mesh(const Domain& domain, const ConvexFunction& f, const Options& options) {
  options.validate();
  if (!options.region_seeds.empty())
    throw InputError("seeds per region run the lp-cvt energy and the levy-liu baseline, not the ovt energy");
  if (options.method == Method::LevyLiu)
    throw InputError("the levy-liu method is the baseline of the lp-cvt energy: the ovt energy runs with the exact "
                     "and hierarchical methods");
  if (options.solver.p != 2)
    throw InputError("the ovt energy has no power p: p must be 2 (got " + std::to_string(options.solver.p) + ")");
  if (options.ovt.density && options.ovt.sizing)
    throw InputError("ovt: a density modulation and a sizing field exclude each other (eq. 25 sets the density)");
  Options largest = options;  // refinement may grow the seeds to the budget asked for
  largest.seeds = std::max(options.seeds, options.ovt.max_seeds);
  check_memory(domain, largest);
  check_convexity(f, domain);
  const Field::Scalar rho = options.ovt.sizing ? ovt_sizing_density(f, options.ovt.sizing) : options.ovt.density;
  const OvtModel model(f, rho);
  const Field sizes = model.size_field();
  validate_field(sizes, domain, 2);
  // The falloff multiplies the size field's density, rho (det Hess f)^(1/3):
  // the same factor on rho gives OVT the falloff's seed density.
  const WithFalloff with_falloff = [&f, rho](const Field&, const Field::Scalar& factor) {
    return std::make_unique<OvtModel>(f, [rho, factor](const Vec3& y) { return (rho ? rho(y) : 1.0) * factor(y); });
  };
  const auto finish = [&](Result out, std::optional<OvtQuality> quality, const RefinementSummary* refinement) {
    out.report.field = f.name();
    if (refinement) out.report.refinement = *refinement;
    out.dual_tetrahedra = ovt_dual_triangulation(f, out.seeds, Region::voi(domain));
    if (options.quality_report) {
      if (!quality)
        quality = assess_ovt_quality(out.mesh, out.seeds, check_mesh(out.mesh, -1).cell_volume, f, domain, rho);
      for (CellArray& a : quality->cell_data) out.cell_data.push_back(std::move(a));
      quality->cell_data.clear();
      out.report.ovt_quality = std::move(quality);
    }
    return out;
  };
  const bool refine = options.ovt.refine && options.method == Method::Exact;
  if (options.ovt.max_seeds > 0 && !refine)
    throw InputError("ovt refinement (Algorithm 1) runs with the exact method");
  if (!refine)
    return finish(run_pipeline(domain, {Part{&domain, &model, options.seeds}}, nullptr, sizes, nullptr, with_falloff, options),
                  std::nullopt, nullptr);
  const int budget = options.ovt.max_seeds > 0 ? options.ovt.max_seeds : OvtOptions::default_budget(options.seeds);
  if (budget < options.seeds)
    throw InputError("ovt refinement: the largest number of seeds (" + std::to_string(budget) +
                     ") is below the number to start from (" + std::to_string(options.seeds) + ")");
  const ThreadLimit limit(options.threads);
  const auto start = std::chrono::steady_clock::now();
  // Each converged solve gets what is left of the time limit; one stopped or
  // out of time in a round stops after its first iteration, with those seeds.
  const ConvergedSolve solve = [&](std::vector<Vec3> seeds) {
    Options refined = options;
    refined.seeds = static_cast<int>(seeds.size());
    refined.initial_seeds = std::move(seeds);
    check_memory(domain, refined);
    if (options.time_limit > 0)
      refined.time_limit = std::max(
          options.time_limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1e-9);
    return run_pipeline(domain, {Part{&domain, &model, refined.seeds}}, nullptr, sizes, nullptr, with_falloff, refined);
  };
  std::vector<Vec3> first = options.initial_seeds.empty() ? sample_seeds(domain, sizes, options.seeds, options.random_seed)
                                                          : options.initial_seeds;
  RefinementSummary summary;
  OvtQuality quality;
  Result out = refine_ovt(std::move(first), domain, model, rho, timed_solver(options, start, true), budget, solve,
                          summary, quality);
  return finish(std::move(out), std::move(quality), &summary);
}

}  // namespace cvtmesh
