// Errors raised at the API boundary for invalid input.
#pragma once
#include <stdexcept>
#include <string>

namespace cvtmesh {

/// Anything the caller got wrong (a file, an option, a field, an output path
/// that cannot be written): the message names the culprit. It is the only
/// exception cvtmesh throws for such errors.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cvtmesh
