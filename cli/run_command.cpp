// cvtmesh run: optimise seeds in a domain and write the mesh, its report and its seeds.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <unistd.h>

#include "cases.hpp"
#include "commands.hpp"
#include "field_options.hpp"
#include "output_files.hpp"
#include "progress.hpp"
#include "region_seeds.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/io/openfoam_writer.hpp"
#include "cvtmesh/io/polymesh_io.hpp"
#include "cvtmesh/io/seeds_io.hpp"
#include "cvtmesh/io/surface_io.hpp"

namespace cvtmesh::cli {

namespace {

struct RunArgs {
  std::string case_name, domain = "box", field = "iso", normalise = "max", sampling = "auto", method = "exact",
              descent = "lbfgs", energy = "lp-cvt", function;
  double sizing = 0;
  int refine_to = 0;
  bool no_refine = false;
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

int run(RunArgs a, const CLI::App& cmd) {
  if (!a.case_name.empty()) {
    const cli::Case& c = find_case(a.case_name);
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
  if (!ovt && a.no_refine) throw InputError("--no-refine is the ovt energy's: give --energy ovt");
  if (a.no_refine && cmd.count("--refine-to")) throw InputError("--no-refine and --refine-to exclude each other");
  opt.ovt.refine = !a.no_refine;
  opt.ovt.max_seeds = a.refine_to;
  opt.method = parse_method(a.method);
  opt.seeds = a.seeds;
  if (!a.seeds_per_region.empty()) opt.region_seeds = parse_region_seeds(a.seeds_per_region, domain);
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
    return !interrupted();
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

}  // namespace

Command add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  RunArgs& ra = *args;
  CLI::App* run_cmd = app.add_subcommand("run", "optimise seeds and write the polyhedral mesh");
  std::string case_help = "a preset of the paper's cases:";
  for (const auto& c : cases())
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
                      "ovt: Algorithm 1 (exact method, on by default) refines from --seeds until the sampling "
                      "conditions hold, up to this many seeds (default 64 times --seeds)");
  run_cmd->add_flag("--no-refine", ra.no_refine,
                    "ovt: keep the --seeds asked for (no Algorithm 1 refinement; the conditions are only measured)");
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
  return {run_cmd, [args, run_cmd] { return run(*args, *run_cmd); }};
}

}  // namespace cvtmesh::cli
