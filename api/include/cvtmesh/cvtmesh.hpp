// cvtmesh's C++ API: fill a volume of interest with an anisotropic centroidal
// Voronoi tessellation that follows a density and anisotropy field.
//
//   cvtmesh::Domain voi = cvtmesh::load_domain("torus");
//   cvtmesh::Field field = cvtmesh::make_field("radial", voi);
//   cvtmesh::Options opt;  opt.seeds = 5000;  opt.solver.p = 4;
//   cvtmesh::Result r = cvtmesh::mesh(voi, field, opt);
//   cvtmesh::write_vtu("out.vtu", r.mesh, r.cell_data);
//
// or, with cells that follow the Hessian of a convex function (OVT):
//
//   cvtmesh::ConvexFunction f = cvtmesh::make_convex_function("g1", voi);
//   cvtmesh::Result r = cvtmesh::mesh(voi, f, opt);
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cvtmesh/engine/convex_function.hpp"
#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/solver.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include "cvtmesh/io/vtu_writer.hpp"
#include "cvtmesh/merge/hierarchy.hpp"
#include "cvtmesh/merge/merge.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/clean_mesh.hpp"
#include "cvtmesh/postprocess/ovt_quality.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"
#include "cvtmesh/postprocess/quality.hpp"

namespace cvtmesh {

/// How the seeds are optimised.
enum class Method {
  Exact,         ///< the restricted diagram in the VOI at every step
  Hierarchical,  ///< kd-tree leaves and merges over the bounding box, one final clip (IV-D)
  /// The baseline of V-A: the exact method's solver on the energy of Levy and
  /// Liu, M constant in each VOI tetrahedron (engine/levy_liu.hpp).
  LevyLiu,
};
/// Hierarchical method: what fills the bounding box B around the VOI (IV-D3).
enum class Preprocess {
  Seeds,    ///< floor(N int_B rho / int_VOI rho) seeds fill B
  Density,  ///< N seeds, rho falling off away from the VOI
  None,     ///< N seeds
};
const char* to_string(Method m);
const char* to_string(Preprocess p);
/// "exact", "hierarchical" or "levy-liu"; InputError naming the text otherwise.
Method parse_method(const std::string& text);
/// "seeds", "density" or "none"; InputError naming the text otherwise.
Preprocess parse_preprocess(const std::string& text);

/// What a long run reports as it goes (Options::on_progress).
struct Progress {
  double seconds = 0;             ///< since the optimisation started
  double remaining_seconds = -1;  ///< an estimate; negative when unknown (always, for the exact method)
  double energy = 0;              ///< of the iteration, leaf or merge that just ended
  const IterationRecord* iteration = nullptr;    ///< exact method: the iteration just accepted
  const HierarchyProgress* hierarchy = nullptr;  ///< hierarchical method: leaves and merges done
};

/// The Optimal Voronoi Tessellation's own settings (mesh with a ConvexFunction, engine/ovt.hpp).
struct OvtOptions {
  /// rho of eq. (22), modulating the approximation error (empty: 1).
  Field::Scalar density;
  /// A sizing field h: cells of volume about h^3, through rho of eq. (25)
  /// (empty: the sizes that f's Hessian gives, eq. 20). Excludes density.
  Field::Scalar sizing;
  /// Algorithm 1 (exact method): from Options::seeds, rounds of 10 descent
  /// iterations alternate with a site inserted beside every cell that breaks
  /// a sampling condition; then the solve to convergence, and again while the
  /// converged mesh breaks one, up to max_seeds. Off: the N seeds asked for,
  /// the conditions only measured. The hierarchical method keeps N.
  bool refine = true;
  /// The most seeds refinement may reach; 0: default_budget(Options::seeds).
  int max_seeds = 0;
  static int default_budget(int seeds) { return static_cast<int>(std::min<long long>(64LL * seeds, 50000000)); }
};

/// How Algorithm 1 ended (Report::refinement).
struct RefinementSummary {
  int rounds = 0;            ///< of 10 descent iterations, each followed by splits
  int converged_solves = 0;  ///< solves to convergence, each followed by a judgement
  int inserted = 0;          ///< sites inserted in all
  /// conditions_hold: the converged mesh meets conditions 2-4 | no_progress:
  /// a converged solve left more than half the offenders of the one before |
  /// budget: max_seeds reached | not_converged: a solve ended otherwise
  std::string end;
  bool conditions_hold = false;
  /// The converged mesh's cells beyond gamma (all cells) and beta_0 (interior cells).
  int over_gamma = 0, over_beta0 = 0;
};

/// The hierarchical method's own settings (IV-D).
struct HierarchicalOptions {
  int depth = 0;                  ///< kd-tree levels at most: 1 is one leaf, d up to 2^(d-1) leaves, 0 no bound
  int leaf_seeds = 1000;          ///< about this many seeds per leaf
  Preprocess preprocess = Preprocess::Seeds;
  double min_volume = 0.1;        ///< drop seeds whose clipped cell keeps less than this of its box cell
  MergeOptions merge;             ///< junction re-optimisation
};

struct Options {
  Method method = Method::Exact;
  int seeds = 1000;               ///< number of seeds N
  int threads = 0;                ///< 0 = all cores
  std::uint64_t random_seed = 1;  ///< fixed default: the same input gives the same mesh
  std::vector<Vec3> initial_seeds;  ///< optional: used instead of sampling
  /// Test 3, region by region: the number of seeds of each region of the VOI
  /// (by region id; every region needs one, `seeds` is then unused). Each
  /// region is optimised and meshed on its own, no cell crosses an interface,
  /// and the faces on each interface are the common refinement of both sides'.
  std::map<int, int> region_seeds;
  SolverOptions solver;           ///< p, iterations, tolerance, descent
  /// Both methods: end the optimisation after this many seconds (0: no limit)
  /// with the seeds reached (status time_limit); the mesh is built from them.
  double time_limit = 0;
  HierarchicalOptions hierarchical;  ///< the hierarchical method's own settings
  OvtOptions ovt;                    ///< OVT's own settings (mesh with a ConvexFunction)
  /// Both methods: welding of the sliver faces and tiny edges clipping leaves.
  /// Off by default: the exact diagram has planar faces orthogonal to the seed
  /// vectors, which welding gives up for larger smallest faces and edges.
  CleanOptions clean;
  /// Both methods: merging of the small boundary faces where cells barely
  /// cross a bend of a faceted curved surface (see BoundaryMerge). Off by
  /// default: the mesh then tiles the VOI exactly with planar faces.
  /// Cannot be combined with welding, which keeps points on planar facets.
  BoundaryMerge boundary;
  /// Both methods: called after every accepted iteration (exact) or every
  /// leaf and merge (hierarchical), one call at a time; returning false stops
  /// the optimisation with the seeds reached (status stopped), and the mesh
  /// is built from them. solver.on_iteration, if also set, is called first.
  std::function<bool(const Progress&)> on_progress;
  /// Refuse up front (InputError, with the estimate) a run whose estimated
  /// peak memory exceeds the machine's available memory.
  bool check_memory = true;
  /// The finite-volume quality measures (Report::quality) and the per-cell
  /// arrays (Result::cell_data). Off, a large mesh is finished sooner and in
  /// less memory; the report keeps the energy, gradient and shape statistics.
  bool quality_report = true;
  /// Throws InputError naming the first invalid option.
  void validate() const;
};

/// mean, standard deviation, min, max
struct Statistics {
  double mean = 0, std = 0, min = 0, max = 0;
  static Statistics of(const std::vector<double>& v);
};

/// Region by region (Options::region_seeds): how one region's solve ended.
struct RegionSummary {
  int region = 0, seeds = 0, cells = 0, iterations = 0;
  double energy = 0;
  Termination status = Termination::Converged;
};

struct Report {
  Method method = Method::Exact;
  std::string energy_model = "lp-cvt";  ///< lp-cvt, levy-liu or ovt
  std::string domain, field;            ///< field: the Lp field's name, or ovt's convex function
  std::string normalisation = "max";    ///< eq. (10)'s normalisation of the Lp field (to_string(Normalisation))
  std::string field_sampling = "cubature";  ///< where the Lp energy sampled the field (Field::resolved_sampling)
  int seeds = 0, cells = 0, p = 2, threads = 0;
  double energy = 0;
  double domain_volume = 0, cells_volume = 0;
  int merged_boundary_faces = 0;
  double merge_volume = 0;  ///< cells_volume - domain_volume caused by those merges
  int merged_interface_faces = 0;  ///< region by region: the same across bends of interfaces
  bool valid = false;  ///< the mesh tiles the VOI and every cell is closed
  std::vector<std::string> problems;  ///< an invalid mesh: the first few faults found
  /// The seeds were moved by this fraction of a cell size, because those
  /// optimised were in a degenerate position whose mesh was not valid (0: not moved).
  double seed_perturbation = 0;
  double wall_seconds = 0;
  int iterations = 0, evaluations = 0;  ///< hierarchical: summed over leaves and merges
  /// Hierarchical: converged when every leaf and merge converged, else the
  /// first other status.
  Termination status = Termination::Converged;
  std::vector<StageSummary> stages;  ///< exact method: how each stage ended (region after region)
  std::vector<RegionSummary> regions;  ///< region by region only
  Statistics grad_norm, shape_ratio;
  std::vector<IterationRecord> history;
  std::vector<QualityStat> quality;  ///< finite-volume quality (see quality.hpp)
  /// OVT with the quality report: its sampling conditions (ovt_quality.hpp),
  /// without the per-cell arrays (those are in Result::cell_data).
  std::optional<OvtQuality> ovt_quality;
  /// OVT by Algorithm 1 (OvtOptions::refine, exact method).
  std::optional<RefinementSummary> refinement;
  CleanReport cleaning;
  // Hierarchical method only:
  int leaves = 0, merges = 0, junction_seeds = 0, removed_seeds = 0, bounding_box_seeds = 0;
  std::vector<std::pair<std::string, double>> stage_seconds;  ///< split, leaves, merges, postprocess, polish
  int leaf_iterations = 0, leaf_evaluations = 0, merge_iterations = 0, merge_evaluations = 0;
  std::vector<std::pair<std::string, int>> leaf_status, merge_status;  ///< counts by status
  /// The boundary cells re-optimised in the VOI after the clip (merge/boundary_polish.hpp).
  int polish_seeds = 0, polish_iterations = 0, polish_evaluations = 0;
  Termination polish_status = Termination::Converged;
};

struct Result {
  PolyMesh mesh;
  std::vector<Vec3> seeds;          ///< N optimised seeds
  /// seed_id, region, volume, energy, shape_ratio, grad_norm, then the quality measures
  std::vector<CellArray> cell_data;
  Report report;
  /// OVT: the dual triangulation T of the seeds (ovt_dual_triangulation), for write_tetrahedra_vtu.
  std::vector<std::array<int, 4>> dual_tetrahedra;
};

/// Runs the whole pipeline. Throws InputError for invalid options or fields.
Result mesh(const Domain& domain, const Field& field, const Options& options);
/// The same with the OVT energy of the convex function f (Budninskiy et
/// al. 2016): power cells that follow Hess f, modulated by options.ovt. The
/// exact and hierarchical methods; p must be 2 (E_OVT has no power). Throws InputError
/// where f is not convex on the domain.
Result mesh(const Domain& domain, const ConvexFunction& f, const Options& options);

/// The report as a JSON document.
std::string report_json(const Report& report);

}  // namespace cvtmesh
