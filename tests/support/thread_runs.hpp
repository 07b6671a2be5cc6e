// The same run on one thread and on two, for the determinism tests: the
// second must really have run on two threads, or the comparison is vacuous.
#pragma once
#include <catch2/catch.hpp>
#include <utility>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/parallel.hpp"

namespace cvtmesh::test {

/// input: the Field of an Lp-CVT run or the ConvexFunction of an OVT run.
template <class Input>
std::pair<Result, Result> run_on_one_and_two_threads(const Domain& domain, const Input& field, Options opt) {
  opt.threads = 1;
  Result one = mesh(domain, field, opt);
  opt.threads = 2;
  const ThreadCensus census;
  Result two = mesh(domain, field, opt);
  INFO("threads that ran the 2-thread run: " << census.threads() << " (the test needs two cores)");
  REQUIRE(census.threads() >= 2);
  return {std::move(one), std::move(two)};
}

}  // namespace cvtmesh::test
