// cvtmesh: the command line over the C++ API.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cases.hpp"
#include "region_seeds.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/ovt.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/io/atomic_file.hpp"
#include "cvtmesh/io/openfoam_writer.hpp"
#include "cvtmesh/io/polymesh_io.hpp"
#include "cvtmesh/io/seeds_io.hpp"
#include "cvtmesh/io/surface_io.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"

namespace {

using namespace cvtmesh;

// SIGINT (Ctrl-C) asks the run to stop at its next iteration, leaf or merge,
// and to write what it has (status "stopped"); a second one kills it.
volatile std::sig_atomic_t interrupted = 0;

void on_interrupt(int) { interrupted = 1; }

void stop_on_interrupt() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

void print_progress(const Progress& pr, bool terminal) {
  char line[200] = "";
  if (const IterationRecord* r = pr.iteration) {
    std::snprintf(line, sizeof line, "%-7s p=%-2d iter %4d  energy %.10e  |grad| %.3e  %.2fs", to_string(r->stage), r->p,
                  r->iteration, r->energy, r->grad_norm, r->seconds);
  } else if (const HierarchyProgress* h = pr.hierarchy) {
    char left[32] = "";
    if (pr.remaining_seconds >= 0) std::snprintf(left, sizeof left, ", about %.0fs left", pr.remaining_seconds);
    std::snprintf(line, sizeof line, "leaves %d/%d  merges %d/%d  %s energy %.6e  %.1fs%s", h->leaves_done, h->leaves,
                  h->merges_done, h->merges, h->finished, pr.energy, pr.seconds, left);
  }
  if (terminal) std::fprintf(stderr, "\r%s\x1b[K", line);
  else std::fprintf(stderr, "%s\n", line);
  std::fflush(stderr);
}

struct RunArgs {
  std::string case_name, domain = "box", field = "iso", normalise = "max", sampling = "auto", method = "exact",
              descent = "lbfgs", energy = "lp-cvt", function;
  double sizing = 0;
  int refine_to = 0;
  std::string out = "mesh.vtu", report, seeds_out, seeds_in, openfoam, tetgen = kSurfaceSwitches, dual_out;
  std::string seeds_per_region;
  int seeds = 1000, p = 2, threads = 0, max_iter = SolverOptions{}.max_iterations,
      lloyd_iter = SolverOptions{}.lloyd_iterations;
  std::uint64_t seed = 1;
  double tolerance = SolverOptions{}.tolerance, energy_tolerance = SolverOptions{}.energy_tolerance,
         gradient_tolerance = SolverOptions{}.gradient_tolerance,
         warm_start_tolerance = SolverOptions{}.warm_start_tolerance;
  bool quiet = false;
  bool euclidean_lloyd = false;
  bool ascii = false;
  bool memory_check = true;
  bool quality = true;
  bool write_invalid = false;
  double time_limit = 0;
  int depth = HierarchicalOptions{}.depth, leaf_seeds = HierarchicalOptions{}.leaf_seeds,
      merge_rounds = MergeOptions{}.rounds, merge_band = MergeOptions{}.band,
      merge_iter = MergeOptions{}.max_iterations;
  std::string preprocess = "seeds";
  double min_volume = 0.1;
  bool no_reopt = false;
  bool openfoam_binary = false;
  double sliver_face = CleanOptions{}.sliver_face, tiny_edge = CleanOptions{}.tiny_edge,
         max_shift = CleanOptions{}.max_shift;
  double boundary_skewness = BoundaryMerge{}.max_skewness, feature_angle = BoundaryMerge{}.feature_angle;
};

struct EnergyArgs {
  std::string domain = "box", field = "iso", normalise = "max", sampling = "auto", method = "exact", seeds_in,
              gradient_out, energy = "lp-cvt", function;
  int p = 2, threads = 0;
};

// An output whose directory is missing or not writable is refused before the
// run, not after it.
void check_writable(const std::string& path, const char* option) {
  if (path.empty()) return;
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent) || ::access(parent.c_str(), W_OK) != 0)
    throw InputError(std::string(option) + " " + path + ": the directory " + parent.string() +
                     " does not exist or is not writable");
}

// --energy and --function: the convex function when the energy is ovt.
bool ovt_energy(const std::string& energy, const std::string& function) {
  if (energy != "lp-cvt" && energy != "ovt")
    throw InputError("--energy must be lp-cvt or ovt (got '" + energy + "')");
  if (energy == "ovt" && function.empty()) throw InputError("--energy ovt needs --function (g1, g2, g3 or aspect:A)");
  if (energy != "ovt" && !function.empty()) throw InputError("--function is the ovt energy's: give --energy ovt");
  return energy == "ovt";
}

// The Lp field's options (--field, --normalise, --field-sampling): refused
// with the ovt energy, else parsed before anything is loaded.
struct LpFieldOptions {
  Normalisation normalisation;
  FieldSampling sampling;
};

LpFieldOptions lp_field_options(bool ovt, const std::string& normalise, const std::string& sampling,
                                const CLI::App& cmd) {
  if (ovt && cmd.count("--field")) throw InputError("--field is the lp-cvt energy's: the ovt energy follows --function");
  if (ovt && cmd.count("--normalise")) throw InputError("--normalise is the lp-cvt energy's: give --energy lp-cvt");
  if (ovt && cmd.count("--field-sampling"))
    throw InputError("--field-sampling is the lp-cvt energy's: give --energy lp-cvt");
  return {parse_normalisation(normalise), parse_field_sampling(sampling)};
}

// The field of --field with those options (iso, unused, under the ovt energy).
Field lp_field(bool ovt, const std::string& spec, const LpFieldOptions& o, const Domain& domain) {
  Field field = make_field(ovt ? "iso" : spec, domain);
  field.set_normalisation(o.normalisation);
  field.set_sampling(o.sampling);
  return field;
}

void write_text(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

int run(RunArgs a, const CLI::App& cmd) {
  if (!a.case_name.empty()) {
    const cli::Case& c = cli::find_case(a.case_name);
    if (cmd.count("--domain") == 0) a.domain = c.domain;
    if (cmd.count("--field") == 0) a.field = c.field;
    if (cmd.count("--seeds") == 0) a.seeds = c.seeds;
    if (cmd.count("--p") == 0) a.p = c.p;
    if (c.by_region && cmd.count("--seeds-per-region") == 0) a.seeds_per_region = std::to_string(a.seeds);
  }
  if (a.descent != "lbfgs" && a.descent != "steepest")
    throw InputError("--descent must be lbfgs or steepest (got '" + a.descent + "')");
  check_writable(a.out, "--out");
  check_writable(a.report, "--report");
  check_writable(a.seeds_out, "--seeds-out");
  check_writable(a.openfoam, "--openfoam");
  check_writable(a.dual_out, "--dual-out");
  if (!a.dual_out.empty() && a.energy != "ovt") throw InputError("--dual-out is the ovt energy's: give --energy ovt");
  const bool ovt = ovt_energy(a.energy, a.function);
  const LpFieldOptions lp = lp_field_options(ovt, a.normalise, a.sampling, cmd);
  if (!ovt && cmd.count("--sizing")) throw InputError("--sizing is the ovt energy's: give --energy ovt");
  if (cmd.count("--sizing") && !(a.sizing > 0 && std::isfinite(a.sizing)))
    throw InputError("--sizing must be a positive length (got " + std::to_string(a.sizing) + ")");
  const Domain domain = load_domain(a.domain, a.tetgen);
  Field field = lp_field(ovt, a.field, lp, domain);
  const std::optional<ConvexFunction> function =
      ovt ? std::optional<ConvexFunction>(make_convex_function(a.function, domain)) : std::nullopt;
  Options opt;
  if (a.sizing > 0) opt.ovt.sizing = [h = a.sizing](const Vec3&) { return h; };
  if (!ovt && cmd.count("--refine-to")) throw InputError("--refine-to is the ovt energy's: give --energy ovt");
  opt.ovt.max_seeds = a.refine_to;
  opt.method = parse_method(a.method);
  opt.seeds = a.seeds;
  if (!a.seeds_per_region.empty()) opt.region_seeds = cli::parse_region_seeds(a.seeds_per_region, domain);
  opt.threads = a.threads;
  opt.random_seed = a.seed;
  if (!a.seeds_in.empty()) {
    opt.initial_seeds = read_points(a.seeds_in);
    opt.seeds = static_cast<int>(opt.initial_seeds.size());
  }
  opt.hierarchical.depth = a.depth;
  opt.hierarchical.leaf_seeds = a.leaf_seeds;
  opt.hierarchical.preprocess = parse_preprocess(a.preprocess);
  opt.hierarchical.min_volume = a.min_volume;
  opt.hierarchical.merge.reoptimise = !a.no_reopt;
  opt.hierarchical.merge.rounds = a.merge_rounds;
  opt.hierarchical.merge.band = a.merge_band;
  opt.hierarchical.merge.max_iterations = a.merge_iter;
  opt.clean.sliver_face = a.sliver_face;
  opt.clean.tiny_edge = a.tiny_edge;
  opt.clean.max_shift = a.max_shift;
  // An OpenFOAM case passes checkMesh at the defaults: skewed boundary faces
  // are merged unless the limit was given, or welding (which excludes it) was asked for.
  const bool welding = a.sliver_face > 0 || a.tiny_edge > 0;
  opt.boundary.max_skewness = cmd.count("--boundary-skewness") || a.openfoam.empty() || welding
                                  ? a.boundary_skewness
                                  : BoundaryMerge::openfoam_skewness;
  opt.boundary.feature_angle = a.feature_angle;
  opt.solver.p = a.p;
  opt.solver.max_iterations = a.max_iter;
  opt.solver.lloyd_iterations = a.lloyd_iter;
  opt.solver.lloyd_in_metric = !a.euclidean_lloyd;
  opt.solver.tolerance = a.tolerance;
  opt.solver.energy_tolerance = a.energy_tolerance;
  opt.solver.gradient_tolerance = a.gradient_tolerance;
  opt.solver.warm_start_tolerance = a.warm_start_tolerance;
  opt.time_limit = a.time_limit;
  opt.check_memory = a.memory_check;
  opt.quality_report = a.quality;
  opt.solver.descent = a.descent == "steepest" ? Descent::Steepest : Descent::LBFGS;
  // One line rewritten in place on a terminal, plain lines otherwise.
  const bool terminal = ::isatty(::fileno(stderr));
  const bool quiet = a.quiet;
  opt.on_progress = [terminal, quiet](const Progress& pr) {
    if (!quiet) print_progress(pr, terminal);
    return !interrupted;
  };
  stop_on_interrupt();
  const Result res = function ? mesh(domain, *function, opt) : mesh(domain, field, opt);
  if (!a.quiet && terminal) std::fputc('\n', stderr);
  const Report& r = res.report;
  // An invalid mesh is never written as a result: the report and the seeds
  // are (they reproduce the case), the mesh files only when asked for.
  if (!r.valid)
    std::fprintf(stderr, "cvtmesh: error: the mesh is not valid (%s); %s\n",
                 r.problems.empty() ? "its volume differs from the VOI's" : r.problems.front().c_str(),
                 a.write_invalid ? "written as asked (--write-invalid)" : "no mesh written");
  if (r.valid || a.write_invalid) {
    if (!a.out.empty()) write_vtu(a.out, res.mesh, res.cell_data, a.ascii ? VtuEncoding::Ascii : VtuEncoding::Binary);
    if (!a.openfoam.empty()) write_openfoam(a.openfoam, res.mesh, a.openfoam_binary);
    if (!a.dual_out.empty())
      write_tetrahedra_vtu(a.dual_out, res.seeds, res.dual_tetrahedra, {},
                           a.ascii ? VtuEncoding::Ascii : VtuEncoding::Binary);
  }
  if (!a.report.empty()) write_text(a.report, report_json(res.report));
  if (!a.seeds_out.empty()) write_points(a.seeds_out, res.seeds);
  std::printf("%s: %d cells, energy %.17g, volume %.17g of %.17g, %s, %s, %.2f s\n", to_string(r.method), r.cells,
              r.energy, r.cells_volume, r.domain_volume, r.valid ? "valid" : "INVALID", to_string(r.status),
              r.wall_seconds);
  return r.valid ? 0 : 1;
}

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

struct CheckArgs {
  std::string path, report;
  double volume = -1, tolerance = 1e-8;
};

// Exit 0 only when the mesh is valid: conforming, closed cells that tile a
// watertight boundary, convex cells with planar inner faces (and the volume, if
// given). Warped boundary faces are reported, not failed: merging across bends
// of a curved surface makes them on purpose.
int check(const CheckArgs& a) {
  std::vector<std::string> problems;
  const PolyMesh mesh = read_polymesh(a.path, problems);
  if (mesh.cell_count() == 0) throw InputError(a.path + ": the mesh has no cells");
  const MeshCheck closed = check_mesh(mesh, a.volume, 1e-9);
  const ShapeCheck shape = check_shapes(mesh, a.tolerance);
  const Quality quality = assess_quality(mesh, {});
  const int boundary = static_cast<int>(std::count(mesh.neighbour.begin(), mesh.neighbour.end(), -1));
  std::printf("%s: %d cells, %d faces (%d on the boundary), %zu points\n", a.path.c_str(), mesh.cell_count(),
              mesh.face_count(), boundary, mesh.points.size());
  std::printf("volume %.17g%s\n", closed.total_volume,
              a.volume >= 0 ? (" (expected " + std::to_string(a.volume) + ")").c_str() : "");
  auto line = [](const char* what, bool ok, const std::string& detail) {
    std::printf("  %-20s %s%s\n", what, ok ? "yes" : "NO", detail.c_str());
  };
  line("conforming", problems.empty(), "");
  line("closed cells", closed.open_cells == 0 && closed.bad_faces == 0 && closed.inverted_cells == 0,
       closed.open_cells ? " (" + std::to_string(closed.open_cells) + " open)" : "");
  line("watertight", shape.open_boundary_edges == 0, "");
  line("convex cells", shape.non_convex_cells == 0,
       " (across internal faces; largest excess " + std::to_string(shape.max_concavity) + " cell sizes; " +
           std::to_string(shape.concave_boundary_cells) + " cells follow a concave boundary)");
  line("planar inner faces", shape.warped_faces == 0,
       " (largest warp " + std::to_string(shape.max_warp) + " cell sizes)");
  std::printf("  %-20s %d warped (largest warp %g cell sizes; expected only where faces were merged across "
              "bends of a curved surface)\n",
              "boundary faces", shape.warped_boundary_faces, shape.max_boundary_warp);
  std::printf("quality (mean, min, max):\n");
  for (const QualityStat& q : quality.stats)
    std::printf("  %-26s %12.6g %12.6g %12.6g\n", q.name.c_str(), q.mean, q.min, q.max);
  for (const std::string& p : problems) std::printf("  problem: %s\n", p.c_str());
  for (const std::string& p : closed.problems) std::printf("  problem: %s\n", p.c_str());
  for (const std::string& p : shape.problems) std::printf("  problem: %s\n", p.c_str());
  const bool valid = problems.empty() && closed.valid && shape.non_convex_cells == 0 && shape.warped_faces == 0 &&
                     shape.open_boundary_edges == 0;
  if (!a.report.empty()) {
    nlohmann::json j = {{"valid", valid}, {"cells", mesh.cell_count()}, {"volume", closed.total_volume}};
    for (const QualityStat& q : quality.stats) j["quality"][q.name] = {{"mean", q.mean}, {"min", q.min}, {"max", q.max}};
    write_text(a.report, j.dump(2) + "\n");
  }
  std::printf("%s\n", valid ? "valid" : "INVALID");
  return valid ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cvtmesh: anisotropic centroidal Voronoi tessellations of tetrahedral volumes"};
  app.require_subcommand(1);
  RunArgs ra;
  CLI::App* run_cmd = app.add_subcommand("run", "optimise seeds and write the polyhedral mesh");
  std::string case_help = "a preset of the paper's cases:";
  for (const auto& c : cvtmesh::cli::cases())
    case_help += "\n  " + c.name + " (" + c.domain + ", " + c.field + ", N=" + std::to_string(c.seeds) +
                 (c.by_region ? " per region" : "") + ", p=" + std::to_string(c.p) + "): " + c.what;
  run_cmd->add_option("--case", ra.case_name, case_help);
  run_cmd->add_option("--domain", ra.domain,
                      "box[:x0,y0,z0,x1,y1,z1] | torus[:R,r] | sphere | sphere-hole | cube20 | strata[:n] | a tetrahedral mesh "
                      "(.node/.ele, .mesh, .msh, .vtu, .vtk) | a closed surface (.stl, .off, .obj)")
      ->capture_default_str();
  run_cmd->add_option("--tetgen", ra.tetgen, "TetGen switches for a surface domain (quality: q, volume bound: a)")
      ->capture_default_str();
  run_cmd->add_option("--field", ra.field, "iso | constant | radial[:cx,cy,cz] | well[:cx,cy,cz] | levy | cylinder | periodic | periodic-radial")
      ->capture_default_str();
  run_cmd->add_option("--normalise", ra.normalise,
                      "eq. (10)'s ||D P||_p: max (the largest magnitude, smooth, the density as given) | pnorm (the "
                      "induced p-norm as the paper writes it, which modulates the density with the frame's orientation)")
      ->capture_default_str();
  run_cmd->add_option("--field-sampling", ra.sampling,
                      "where the energy samples a varying field: tetrahedron (once per tetrahedron of a cell's "
                      "fan, integrated in closed form) | frame (the frame and magnitudes once per tetrahedron, the "
                      "density at every cubature point) | cubature (at every cubature point) | auto (tetrahedron "
                      "where the density is uniform and only the anisotropy varies, frame where a framed field's "
                      "density varies too, cubature elsewhere)")
      ->capture_default_str();
  run_cmd->add_option("--energy", ra.energy,
                      "lp-cvt (cells follow --field) | ovt (Optimal Voronoi Tessellation: power cells follow the "
                      "Hessian of --function)")
      ->capture_default_str();
  run_cmd->add_option("--function", ra.function,
                      "ovt: the convex function, g1 (4x^2+y^2+z^2) | g2 (x^4+y^4+z^4+(x-3)^2+(y-3)^2+(z-3)^2) | "
                      "g3 (x^2+y^2+z^4) | aspect:A (A^2x^2+y^2+z^2)");
  run_cmd->add_option("--sizing", ra.sizing, "ovt: cells of about this edge length everywhere (eq. 25)");
  run_cmd->add_option("--refine-to", ra.refine_to,
                      "ovt: Algorithm 1, insert sites beside the cells that break a sampling condition, between "
                      "rounds of 10 Lloyd iterations, up to this many seeds (starting from --seeds)");
  run_cmd->add_option("--dual-out", ra.dual_out,
                      "ovt: the dual triangulation of the seeds (the regular triangulation's connectivity) as a "
                      "tetrahedral VTU");
  run_cmd->add_option("--seeds", ra.seeds, "number of seeds N")->capture_default_str();
  run_cmd->add_option("--seeds-per-region", ra.seeds_per_region,
                      "mesh each region of the domain on its own, with conforming interfaces (Test 3): N for "
                      "every region, N1,N2,... in ascending order of region id, or ID:N,ID:N,...");
  run_cmd->add_option("--p", ra.p, "the power p of the Lp energy, even >= 2")->capture_default_str();
  run_cmd->add_option("--method", ra.method, "exact | hierarchical | levy-liu (the exact method on the baseline energy of Levy and Liu, M constant per VOI tetrahedron)")->capture_default_str();
  run_cmd->add_option("--depth", ra.depth, "hierarchical: kd-tree levels at most, as the paper counts them: 1 is a single leaf (the exact method on the bounding box, clipped once), d allows up to 2^(d-1) leaves, 0 sets no bound (leaves of about --leaf-seeds)")->capture_default_str();
  run_cmd->add_option("--leaf-seeds", ra.leaf_seeds, "hierarchical: about this many seeds per leaf")
      ->capture_default_str();
  run_cmd->add_option("--preprocess", ra.preprocess,
                      "hierarchical: seeds (fill the bounding box in proportion to rho) | density (rho falls off "
                      "outside the VOI) | none")
      ->capture_default_str();
  run_cmd->add_option("--min-volume", ra.min_volume,
                      "hierarchical: drop seeds whose cell keeps less than this fraction of its volume "
                      "when clipped by the VOI")
      ->capture_default_str();
  run_cmd->add_flag("--no-reoptimise", ra.no_reopt, "hierarchical: merge by concatenation only");
  run_cmd->add_option("--merge-rounds", ra.merge_rounds,
                      "hierarchical: rounds of junction re-optimisation per merge, each with fresh constraint balls")
      ->capture_default_str();
  run_cmd->add_option("--merge-band", ra.merge_band,
                      "hierarchical: rings of Delaunay neighbours added to the junction seeds of a merge; the "
                      "constraint balls bound only the band's outer seeds (0: the cells on the cut, as in the paper)")
      ->capture_default_str();
  run_cmd->add_option("--merge-iter", ra.merge_iter, "hierarchical: descent iterations per merge round")
      ->capture_default_str();
  run_cmd->add_option("--sliver-face", ra.sliver_face,
                      "weld away faces of area below this times V^(2/3) of their cell, e.g. 0.005 (0 = keep all)")
      ->capture_default_str();
  run_cmd->add_option("--tiny-edge", ra.tiny_edge, "weld edges shorter than this times V^(1/3), e.g. 0.02 (0 = keep all)")
      ->capture_default_str();
  run_cmd->add_option("--max-shift", ra.max_shift, "welding moves no point farther than this times V^(1/3)")
      ->capture_default_str();
  run_cmd->add_option("--boundary-skewness", ra.boundary_skewness,
                      "merge boundary faces more skewed than this (checkMesh's measure; it fails above 4) with a "
                      "neighbouring boundary face of their cell across a bend of the surface (0 = keep planar "
                      "faces; default 2.5 with --openfoam unless welding, else 0)");
  run_cmd->add_option("--feature-angle", ra.feature_angle, "--boundary-skewness: only across bends of at most this angle (degrees)")
      ->capture_default_str();
  run_cmd->add_option("--threads", ra.threads, "worker threads (0 = all cores)")->capture_default_str();
  run_cmd->add_option("--seed", ra.seed, "random seed of the initial sampling")->capture_default_str();
  run_cmd->add_option("--max-iter", ra.max_iter, "iterations per descent stage at most (a safety net)")->capture_default_str();
  run_cmd->add_option("--lloyd-iter", ra.lloyd_iter, "Lloyd iterations before the descent")->capture_default_str();
  run_cmd->add_flag("--euclidean-lloyd", ra.euclidean_lloyd,
                    "Lloyd on the Euclidean cells even where the anisotropy is uniform (by default it "
                    "iterates on the cells of its metric, which start the descent from stretched cells)");
  run_cmd->add_option("--energy-tolerance", ra.energy_tolerance,
                      "a stage converges when its energy falls by less than this (relative) per iteration over "
                      "the last 10 iterations, or the last quarter of the stage if longer; 0 disables the test")
      ->capture_default_str();
  run_cmd->add_option("--warm-start-tolerance", ra.warm_start_tolerance,
                      "the energy test's tolerance for Lloyd and the stages below the target p")
      ->capture_default_str();
  run_cmd->add_option("--gradient-tolerance", ra.gradient_tolerance,
                      "... or when |grad E| falls below this times its value at the stage's start; 0 disables")
      ->capture_default_str();
  run_cmd->add_option("--tolerance", ra.tolerance, "... or when no seed moved more than this times (V/N)^(1/3) in the last 10 iterations")
      ->capture_default_str();
  run_cmd->add_option("--descent", ra.descent, "lbfgs | steepest")->capture_default_str();
  run_cmd->add_option("--time-limit", ra.time_limit,
                      "end the optimisation after this many seconds with the seeds reached (status time_limit; "
                      "0: none)")
      ->capture_default_str();
  run_cmd->add_option("--out", ra.out, "the mesh (VTU, binary and zlib-compressed); empty to skip")->capture_default_str();
  run_cmd->add_flag("--ascii", ra.ascii, "write the VTU's arrays as text instead of binary");
  run_cmd->add_flag("--write-invalid", ra.write_invalid,
                    "write the mesh files even if the mesh is not valid, for inspection (the exit status is still 1)");
  run_cmd->add_flag("!--no-memory-check", ra.memory_check,
                    "run even if the estimated peak memory exceeds the memory available");
  run_cmd->add_flag("!--no-quality", ra.quality,
                    "skip the quality measures and the per-cell arrays (sooner, in less memory, for large meshes)");
  run_cmd->add_option("--openfoam", ra.openfoam, "an OpenFOAM case directory (constant/polyMesh, system/)");
  run_cmd->add_flag("--openfoam-binary", ra.openfoam_binary, "write the OpenFOAM case in binary format");
  run_cmd->add_option("--report", ra.report, "a JSON report");
  run_cmd->add_option("--seeds-out", ra.seeds_out, "the optimised seeds, one 'x y z' per line");
  run_cmd->add_option("--seeds-in", ra.seeds_in, "initial seeds instead of sampling");
  run_cmd->add_flag("--quiet", ra.quiet, "no progress lines on stderr");

  EnergyArgs ea;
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

  CheckArgs ca;
  CLI::App* check_cmd = app.add_subcommand(
      "check", "verify a mesh (VTU or OpenFOAM polyMesh): conformity, closed cells, watertightness, convexity, "
               "planarity; print its quality. Exit 0 only when valid");
  check_cmd->add_option("mesh", ca.path, "a .vtu file, or an OpenFOAM case or polyMesh directory")->required();
  check_cmd->add_option("--volume", ca.volume, "the volume the cells must sum to (relative 1e-9)");
  check_cmd->add_option("--tolerance", ca.tolerance, "convexity and planarity tolerance, relative to the cell size")
      ->capture_default_str();
  check_cmd->add_option("--report", ca.report, "the result as JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cvtmesh: error: " << e.what() << "\n";
    return 2;
  }
  try {
    if (*run_cmd) return run(ra, *run_cmd);
    if (*check_cmd) return check(ca);
    return energy(ea, *energy_cmd);
  } catch (const cvtmesh::InputError& e) {
    std::cerr << "cvtmesh: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cvtmesh: error: " << e.what() << "\n";
    return 3;
  }
}
