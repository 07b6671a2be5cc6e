// The one gateway to the tasking library: every parallel loop of cvtmesh goes
// through these helpers, so TBB appears nowhere else (but inside CGAL's
// parallel Delaunay insertion, which ThreadLimit bounds as well).
#pragma once
#include <cstddef>
#include <functional>
#include <memory>

namespace cvtmesh {

/// Runs body(i) for i in [0, n), possibly concurrently. Bodies must write only
/// into per-index slots so that results do not depend on scheduling.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body,
                  std::size_t grain = 16);

/// Runs a() and b(), possibly concurrently, and returns when both are done.
void parallel_invoke(const std::function<void()>& a, const std::function<void()>& b);

/// Limits the worker threads for its lifetime (0 = all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;
  static int active();  ///< the thread count in force
 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Counts the distinct threads that run the bodies of parallel_for and
/// parallel_invoke during its lifetime (one census at a time): tests of
/// determinism across thread counts use it to know that two threads did run.
class ThreadCensus {
 public:
  ThreadCensus();
  ~ThreadCensus();
  ThreadCensus(const ThreadCensus&) = delete;
  ThreadCensus& operator=(const ThreadCensus&) = delete;
  int threads() const;
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cvtmesh
