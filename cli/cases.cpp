#include "cases.hpp"

#include "cvtmesh/engine/error.hpp"

namespace cvtmesh::cli {

const std::vector<Case>& cases() {
  // Marin, Bac, Astart 2024, section V.
  static const std::vector<Case> all = {
      {"test1", "box:-1,-1,-1,1,1,1", "levy", 3000, 6, "Test 1: Levy's density in [-1,1]^3, radial anisotropy"},
      {"test2", "sphere-hole", "cylinder", 5000, 4, "Test 2: drilled sphere, density and aspect ratio from the axis"},
      // The paper's geological model is not public: the strata stand in, with
      // "a quadratic density" towards the centre (a well) and "a radial
      // anisotropy, turned towards the center"; "each region is generated
      // using our method with N = 10,000 seeds".
      {"test3", "strata", "well", 10000, 4, "Test 3: three strata meshed region by region, a well at the centre",
       true},
      {"test5-radial", "cube20", "radial", 10000, 4, "Test 5: refined box, radial anisotropy"},
      {"test5-constant", "cube20", "constant", 10000, 4, "Test 5: refined box, constant anisotropy (ratio 2)"},
      {"test5-periodic", "cube20", "periodic", 10000, 4, "Test 5: refined box, rotated periodic density"},
      // The paper's torus: 326,000 seeds in its bounding box for 100,000
      // cells, a box of 3.26 times its volume, 4 (R + r)^2 / (pi^2 R r) = 3.26
      // at R = 1, r = 0.17 (the default torus, r = 0.4, gives 1.99).
      {"TR", "torus:1,0.17", "radial", 100000, 4, "Test 4: torus, radial anisotropy"},
      {"TC", "torus:1,0.17", "constant", 100000, 4, "Test 4: torus, constant anisotropy"},
      {"BD", "box", "periodic", 100000, 4, "Test 4: box, rotated Test 1 density"},
  };
  return all;
}

const Case& find_case(const std::string& name) {
  for (const Case& c : cases())
    if (c.name == name) return c;
  std::string known;
  for (const Case& c : cases()) known += (known.empty() ? "" : ", ") + c.name;
  throw InputError("unknown case '" + name + "' (expected one of " + known + ")");
}

}  // namespace cvtmesh::cli
