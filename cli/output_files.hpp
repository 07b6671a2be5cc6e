// The outputs of the subcommands: refused before the work if they cannot be
// written, and written whole or not at all.
#pragma once
#include <string>

namespace cvtmesh::cli {

/// Throws InputError naming `option` when the directory of `path` is missing
/// or not writable (nothing for an empty path).
void check_writable(const std::string& path, const char* option);

/// `text` to `path`, through a temporary file renamed on success.
void write_text(const std::string& path, const std::string& text);

}  // namespace cvtmesh::cli
