// The options that choose an energy (--energy, --function) and the Lp field
// (--field, --normalise, --field-sampling), shared by run and energy.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh::cli {

/// True when --energy is ovt (which needs --function); throws InputError for
/// an unknown energy or a function given to the lp-cvt energy.
bool ovt_energy(const std::string& energy, const std::string& function);

struct LpFieldOptions {
  Normalisation normalisation;
  FieldSampling sampling;
};

/// Parsed before anything is loaded; refused with the ovt energy.
LpFieldOptions lp_field_options(bool ovt, const std::string& normalise, const std::string& sampling,
                                const CLI::App& cmd);

/// The field of --field with those options (iso, unused, under the ovt energy).
Field lp_field(bool ovt, const std::string& spec, const LpFieldOptions& o, const Domain& domain);

}  // namespace cvtmesh::cli
