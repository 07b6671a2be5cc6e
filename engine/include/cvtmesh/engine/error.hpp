// Errors raised at the API boundary for invalid input.
#pragma once
#include <stdexcept>
#include <string>

namespace cvtmesh {

/// Invalid user input (file, option, field): the message names the culprit.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cvtmesh
