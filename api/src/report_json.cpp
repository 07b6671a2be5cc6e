#include <nlohmann/json.hpp>

#include "cvtmesh/cvtmesh.hpp"

namespace cvtmesh {

namespace {
nlohmann::json stats(const Statistics& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"max", s.max}};
}
}  // namespace

std::string report_json(const Report& r) {
  nlohmann::json j;
  j["method"] = to_string(r.method);
  j["energy_model"] = r.energy_model;
  j["domain"] = r.domain;
  j["field"] = r.field;
  if (r.energy_model != "ovt") j["normalisation"] = r.normalisation;
  if (r.energy_model == "lp-cvt") j["field_sampling"] = r.field_sampling;
  j["seeds"] = r.seeds;
  j["cells"] = r.cells;
  j["p"] = r.p;
  j["energy"] = r.energy;
  j["domain_volume"] = r.domain_volume;
  j["cells_volume"] = r.cells_volume;
  j["valid"] = r.valid;
  j["problems"] = r.problems;
  j["seed_perturbation"] = r.seed_perturbation;
  j["wall_seconds"] = r.wall_seconds;
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["threads"] = r.threads;
  j["status"] = to_string(r.status);
  j["stages"] = nlohmann::json::array();
  for (const StageSummary& s : r.stages)
    j["stages"].push_back({{"stage", to_string(s.stage)}, {"p", s.p}, {"status", to_string(s.status)},
                           {"criterion", to_string(s.criterion)}, {"iterations", s.iterations}});
  if (!r.regions.empty()) {
    j["regions"] = nlohmann::json::array();
    for (const RegionSummary& g : r.regions)
      j["regions"].push_back({{"region", g.region}, {"seeds", g.seeds}, {"cells", g.cells}, {"energy", g.energy},
                              {"iterations", g.iterations}, {"status", to_string(g.status)}});
  }
  if (r.ovt_quality) {
    const OvtQuality& q = *r.ovt_quality;
    nlohmann::json o = {{"hessian_variation_within_gamma", q.hessian_variation_within},
                        {"metric_shape_ratio_within_beta0", q.shape_within},
                        {"modified_volume_spread", q.volume_spread},
                        {"gamma", OvtQuality::gamma},
                        {"beta0", OvtQuality::beta0},
                        {"beta1", OvtQuality::beta1}};
    for (const Histogram& h : q.histograms)
      o["histograms"][h.name] = {{"mean", h.mean}, {"min", h.min}, {"max", h.max}, {"edges", h.edges},
                                 {"counts", h.counts}};
    j["ovt_quality"] = o;
  }
  if (r.refinement) {
    const RefinementSummary& f = *r.refinement;
    j["refinement"] = {{"rounds", f.rounds}, {"converged_solves", f.converged_solves}, {"inserted_seeds", f.inserted},
                       {"end", f.end}, {"conditions_hold", f.conditions_hold}, {"cells_over_gamma", f.over_gamma},
                       {"interior_cells_over_beta0", f.over_beta0}};
  }
  j["grad_norm"] = stats(r.grad_norm);
  j["shape_ratio"] = stats(r.shape_ratio);
  if (r.method == Method::Hierarchical) {
    j["leaves"] = r.leaves;
    j["merges"] = r.merges;
    j["junction_seeds"] = r.junction_seeds;
    j["bounding_box_seeds"] = r.bounding_box_seeds;
    j["removed_seeds"] = r.removed_seeds;
    for (const auto& [stage, sec] : r.stage_seconds) j["stage_seconds"][stage] = sec;
    j["stage_iterations"] = {{"leaves", r.leaf_iterations}, {"merges", r.merge_iterations}};
    j["stage_evaluations"] = {{"leaves", r.leaf_evaluations}, {"merges", r.merge_evaluations}};
    for (const auto& [status, n] : r.leaf_status) j["leaf_status"][status] = n;
    for (const auto& [status, n] : r.merge_status) j["merge_status"][status] = n;
    j["polish"] = {{"seeds", r.polish_seeds}, {"iterations", r.polish_iterations},
                   {"evaluations", r.polish_evaluations}, {"status", to_string(r.polish_status)}};
  }
  for (const QualityStat& q : r.quality) j["quality"][q.name] = {{"mean", q.mean}, {"min", q.min}, {"max", q.max}};
  j["boundary_merge"] = {{"faces_merged", r.merged_boundary_faces},
                         {"volume_change", r.merge_volume},
                         {"interface_faces_merged", r.merged_interface_faces}};
  j["cleaning"] = {{"faces_welded", r.cleaning.faces_welded},
                   {"edges_welded", r.cleaning.edges_welded},
                   {"faces_removed", r.cleaning.faces_removed},
                   {"rejected", r.cleaning.rejected},
                   {"max_shift", r.cleaning.max_shift}};
  j["history"] = nlohmann::json::array();
  for (const auto& h : r.history)
    j["history"].push_back({{"seconds", h.seconds}, {"energy", h.energy}, {"stage", to_string(h.stage)}, {"p", h.p},
                            {"refreshed", h.refreshed}});
  return j.dump(2) + "\n";
}

}  // namespace cvtmesh
