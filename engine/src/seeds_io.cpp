#include "cvtmesh/engine/seeds_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "cvtmesh/engine/atomic_file.hpp"
#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

std::vector<Vec3> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::vector<Vec3> pts;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::istringstream s(line);
    Vec3 p;
    std::string extra;
    if (!(s >> p.x() >> p.y() >> p.z()) || (s >> extra) || !p.allFinite())
      throw InputError(path + ":" + std::to_string(number) + ": expected three finite numbers 'x y z'");
    pts.push_back(p);
  }
  if (pts.empty()) throw InputError(path + ": no points");
  return pts;
}

void write_points(const std::string& path, const std::vector<Vec3>& points) {
  try {
    AtomicFile file(path);
    file.stream().precision(17);
    for (const Vec3& p : points) file.stream() << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    file.commit();
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

}  // namespace cvtmesh
