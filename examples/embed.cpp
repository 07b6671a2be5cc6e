// Embedding cvtmesh: mesh a torus with radially oriented cells and write the
// result for ParaView. Usage: embed [seeds] [out.vtu]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cvtmesh/cvtmesh.hpp"

int main(int argc, char** argv) {
  try {
    const cvtmesh::Domain torus = cvtmesh::load_domain("torus:1,0.4");
    const cvtmesh::Field field = cvtmesh::make_field("radial", torus);
    cvtmesh::Options options;
    options.seeds = argc > 1 ? std::atoi(argv[1]) : 2000;
    options.solver.p = 4;
    options.solver.max_iterations = 30;
    const cvtmesh::Result result = cvtmesh::mesh(torus, field, options);
    cvtmesh::write_vtu(argc > 2 ? argv[2] : "torus.vtu", result.mesh, result.cell_data);
    const cvtmesh::Report& r = result.report;
    std::printf("%d cells, energy %.6e, shape ratio %.3f +- %.3f, %s\n", r.cells, r.energy, r.shape_ratio.mean,
                r.shape_ratio.std, r.valid ? "valid" : "INVALID");
    return r.valid ? 0 : 1;
  } catch (const cvtmesh::InputError& e) {
    std::fprintf(stderr, "embed: %s\n", e.what());
    return 2;
  }
}
