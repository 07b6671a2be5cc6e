#include "cvtmesh/io/seeds_io.hpp"

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/atomic_file.hpp"
#include "text_tokens.hpp"

namespace cvtmesh {

std::vector<Vec3> read_points(const std::string& path) {
  Tokens in(path);
  std::vector<Vec3> pts;
  while (!in.done()) {
    const auto v = in.line_numbers<double>("a point", "three finite numbers 'x y z'", 3);
    if (v.size() != 3) in.fail_last("three finite numbers 'x y z'");
    pts.emplace_back(v[0], v[1], v[2]);
  }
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
