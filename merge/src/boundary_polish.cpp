#include "cvtmesh/merge/boundary_polish.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

namespace {

// The energy of the cells that move with `moving` (their own and their
// Delaunay neighbours'), on the diagram of all seeds in the VOI. Which cells
// those are changes with the topology; a cell that is no moving seed's
// neighbour is exactly as it started, so each summed cell counts by its change
// E_i(x) - E_i(x0), and the objective, F(x) - F(x0) plus the energy the summed
// cells had at the start, is continuous.
class BoundaryEnergy {
 public:
  BoundaryEnergy(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                 std::vector<int> moving)
      : region_(region), energy_(energy), seeds_(seeds), moving_(std::move(moving)) {
    const Evaluation start = evaluate(region_, energy_, seeds_);
    for (const CellIntegrals& c : start.cell) initial_.push_back(c.energy);
    std::vector<int> slot, summed;
    summed_cells(RestrictedDiagram(region_, seeds_, energy_).neighbours(), slot, summed);
    for (int i : summed) offset_ += initial_[i];
  }

  Evaluation operator()(const std::vector<Vec3>& x) const {
    std::vector<Vec3> seeds = seeds_;
    for (std::size_t m = 0; m < moving_.size(); ++m) seeds[moving_[m]] = x[m];
    const RestrictedDiagram rvd(region_, seeds, energy_);
    const Neighbours& nb = rvd.neighbours();
    std::vector<int> slot, summed;
    summed_cells(nb, slot, summed);
    std::vector<CellIntegrals> cell(summed.size());
    std::vector<std::vector<Vec3>> cross(summed.size());
    parallel_for(summed.size(), [&](std::size_t s) {
      thread_local std::vector<ConvexCell> pieces;
      const int i = summed[s];
      rvd.cell(i, pieces);
      cross[s].assign(nb.count(i), Vec3::Zero());
      cell[s] = energy_.integrate(i, seeds, pieces, nb.of(i), cross[s].data());
    });
    Evaluation ev;
    const std::size_t m = moving_.size();
    ev.gradient.resize(m);
    ev.cell.assign(cell.begin(), cell.begin() + m);
    ev.energy = offset_;
    for (std::size_t s = 0; s < summed.size(); ++s) ev.energy += cell[s].energy - initial_[summed[s]];
    for (std::size_t s = 0; s < m; ++s) ev.gradient[s] = cell[s].gradient;
    // dE_i/dx_k of every summed cell i reaches the moving seeds k, in a fixed order.
    for (std::size_t s = 0; s < summed.size(); ++s) {
      const int i = summed[s];
      for (int t = 0; t < nb.count(i); ++t) {
        const int k = nb.begin(i)[t];
        if (slot[k] >= 0 && slot[k] < static_cast<int>(m)) ev.gradient[slot[k]] += cross[s][t];
      }
    }
    ev.topology = nb.hash();
    return ev;
  }

 private:
  // The moving seeds first, then their neighbours: slot[i] is i's place in `summed`.
  void summed_cells(const Neighbours& nb, std::vector<int>& slot, std::vector<int>& summed) const {
    slot.assign(seeds_.size(), -1);
    summed.clear();
    for (int i : moving_) slot[i] = static_cast<int>(summed.size()), summed.push_back(i);
    for (int i : moving_)
      for (const int* k = nb.begin(i); k != nb.end(i); ++k)
        if (slot[*k] < 0) slot[*k] = static_cast<int>(summed.size()), summed.push_back(*k);
  }

  Region region_;
  const CellEnergy& energy_;
  const std::vector<Vec3>& seeds_;
  std::vector<int> moving_;
  std::vector<double> initial_;  // E_i at the start, every cell
  double offset_ = 0;            // the summed cells' energy at the start
};

}  // namespace

std::vector<int> boundary_seeds(const Domain& voi, const std::vector<Vec3>& seeds,
                                const std::optional<PowerSites>& power) {
  const Region region = Region::voi(voi);
  const RestrictedDiagram rvd(region, seeds, power);
  std::vector<char> touches(seeds.size(), 0);
  parallel_for(seeds.size(), [&](std::size_t i) {
    thread_local std::vector<ConvexCell> pieces;
    rvd.cell(static_cast<int>(i), pieces);
    const Domain& d = *region.domain;
    for (const ConvexCell& piece : pieces)
      for (int f = 0; f < piece.face_count(); ++f) {
        const PlaneTag t = piece.face_tag(f);
        if (t.kind() == PlaneKind::Wall ||
            (t.kind() == PlaneKind::TetFace && d.face_on_boundary(static_cast<int>(t.id()))))
          touches[i] = 1;
      }
  });
  std::vector<char> moving = touches;
  const Neighbours& nb = rvd.neighbours();
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (touches[i])
      for (const int* k = nb.begin(static_cast<int>(i)); k != nb.end(static_cast<int>(i)); ++k) moving[*k] = 1;
  std::vector<int> out;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (moving[i]) out.push_back(static_cast<int>(i));
  return out;
}

Objective boundary_objective(const Domain& voi, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                             std::vector<int> moving) {
  return BoundaryEnergy(Region::voi(voi), energy, seeds, std::move(moving));
}

PolishReport polish_boundary(const Domain& voi, const EnergyModel& model, std::vector<Vec3>& seeds,
                             const SolverOptions& solver) {
  PolishReport report;
  const Region region = Region::voi(voi);
  model.check(region);
  const std::unique_ptr<CellEnergy> energy = model.at(solver.p, Derivatives::Gradient);
  const std::vector<int> moving = boundary_seeds(voi, seeds, energy->power_sites(seeds));
  report.moving_seeds = static_cast<int>(moving.size());
  if (moving.empty() || solver.max_iterations == 0) return report;
  const Objective objective = boundary_objective(voi, *energy, seeds, moving);
  std::vector<Vec3> x;
  for (int i : moving) x.push_back(seeds[i]);
  bool late = false;
  const auto go_on = [&](const IterationRecord& rec) {
    late = solver.deadline && std::chrono::steady_clock::now() >= *solver.deadline;
    return !late && (!solver.on_iteration || solver.on_iteration(rec));
  };
  const double h = std::cbrt(voi.volume() / seeds.size());
  StageResult r = descend(x, objective, region.box, solver.p, solver, solver.tolerance * h, go_on);
  if (r.status == Termination::Stopped && late) r.status = Termination::TimeLimit;
  for (std::size_t m = 0; m < moving.size(); ++m) seeds[moving[m]] = x[m];
  report.energy_before = r.initial_energy;
  report.energy_after = r.final_energy;
  report.iterations = r.iterations;
  report.evaluations = r.evaluations;
  report.status = r.status;
  return report;
}

}  // namespace cvtmesh
