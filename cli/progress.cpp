#include "progress.hpp"

#include <signal.h>

#include <csignal>
#include <cstdio>

namespace cvtmesh::cli {

namespace {

volatile std::sig_atomic_t interrupt_received = 0;

void on_interrupt(int) { interrupt_received = 1; }

}  // namespace

void stop_on_interrupt() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

bool interrupted() { return interrupt_received != 0; }

void print_progress(const Progress& pr, bool terminal) {
  char line[200] = "";
  if (const IterationRecord* r = pr.iteration) {
    std::snprintf(line, sizeof line, "%-7s p=%-2d iter %4d  energy %.10e  |grad| %.3e  %.2fs", to_string(r->stage), r->p,
                  r->iteration, r->energy, r->grad_norm, r->seconds);
  } else if (const HierarchyProgress* h = pr.hierarchy) {
    char left[32] = "";
    if (pr.remaining_seconds >= 0) std::snprintf(left, sizeof left, ", about %.0fs left", pr.remaining_seconds);
    std::snprintf(line, sizeof line, "leaves %d/%d  merges %d/%d  %s energy %.6e  %.1fs%s", h->leaves_done, h->leaves,
                  h->merges_done, h->merges, h->finished, pr.energy, pr.seconds, left);
  }
  if (terminal) std::fprintf(stderr, "\r%s\x1b[K", line);
  else std::fprintf(stderr, "%s\n", line);
  std::fflush(stderr);
}

}  // namespace cvtmesh::cli
