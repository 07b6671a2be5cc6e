// Seed and gradient files: one "x y z" line per seed.
#pragma once
#include <string>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// Throws InputError "file:line: expected ..." on malformed lines.
std::vector<Vec3> read_points(const std::string& path);
/// Writes 17 significant digits, through a temporary file.
void write_points(const std::string& path, const std::vector<Vec3>& points);

}  // namespace cvtmesh
