// The run's progress on stderr, and Ctrl-C as a request to stop.
#pragma once
#include "cvtmesh/cvtmesh.hpp"

namespace cvtmesh::cli {

/// From now on SIGINT asks the run to stop at its next iteration, leaf or
/// merge, and to write what it has (status "stopped"); a second one kills it.
void stop_on_interrupt();

/// Whether SIGINT has been received since stop_on_interrupt().
bool interrupted();

/// One line per iteration or hierarchy step: rewritten in place on a
/// terminal, appended otherwise.
void print_progress(const Progress& pr, bool terminal);

}  // namespace cvtmesh::cli
