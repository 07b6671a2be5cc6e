// Removal of the sliver faces and tiny edges that clipping by the VOI leaves
// (a bisector passing close to a VOI vertex or crease). Both are removed by
// welding the two ends of an edge into one point: a tiny edge directly, a
// sliver face by welding its shortest edge until it vanishes.
//
// A weld keeps the VOI's boundary exactly: each point knows the boundary
// planes it lies on, and points only move onto a point that lies on all of
// their planes (or, when they share the same one or two planes, to their
// mean, which stays on them). A weld is undone unless every face it touches
// keeps its orientation and stays flat enough (OpenFOAM's face flatness >= 0.9),
// every cell it touches stays closed with at least four faces, positive volume
// and positive face pyramids, no face pinches, and no point ends farther than
// `max_shift` cell sizes from where it was. So the tiling invariants
// still hold after cleaning; faces that lost or moved a point may be slightly
// warped, which the quality report's planarity measures.
#pragma once

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

struct CleanOptions {
  /// Weld away faces of area below this times V^(2/3), V the smaller volume
  /// of their cells. 0 turns it off.
  double sliver_face = 0;
  /// Weld edges shorter than this times V^(1/3), V the smallest volume of the
  /// cells around them. 0 turns it off.
  double tiny_edge = 0;
  /// No point moves farther than this times V^(1/3) in all.
  double max_shift = 0.05;
};

struct CleanReport {
  int faces_welded = 0;   ///< sliver faces welded away
  int edges_welded = 0;   ///< tiny edges welded to a point
  int faces_removed = 0;  ///< faces that vanished (the welded ones and those they flattened)
  int rejected = 0;       ///< welds undone because they would break the boundary or a cell
  double max_shift = 0;   ///< the largest distance a point moved, relative to its cell's V^(1/3)
};

CleanReport clean_mesh(PolyMesh& mesh, const CleanOptions& options);

}  // namespace cvtmesh
