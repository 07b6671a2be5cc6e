#include "field_options.hpp"

#include "cvtmesh/engine/error.hpp"

namespace cvtmesh::cli {

bool ovt_energy(const std::string& energy, const std::string& function) {
  if (energy != "lp-cvt" && energy != "ovt")
    throw InputError("--energy must be lp-cvt or ovt (got '" + energy + "')");
  if (energy == "ovt" && function.empty()) throw InputError("--energy ovt needs --function (g1, g2, g3 or aspect:A)");
  if (energy != "ovt" && !function.empty()) throw InputError("--function is the ovt energy's: give --energy ovt");
  return energy == "ovt";
}

LpFieldOptions lp_field_options(bool ovt, const std::string& normalise, const std::string& sampling,
                                const CLI::App& cmd) {
  if (ovt && cmd.count("--field")) throw InputError("--field is the lp-cvt energy's: the ovt energy follows --function");
  if (ovt && cmd.count("--normalise")) throw InputError("--normalise is the lp-cvt energy's: give --energy lp-cvt");
  if (ovt && cmd.count("--field-sampling"))
    throw InputError("--field-sampling is the lp-cvt energy's: give --energy lp-cvt");
  return {parse_normalisation(normalise), parse_field_sampling(sampling)};
}

Field lp_field(bool ovt, const std::string& spec, const LpFieldOptions& o, const Domain& domain) {
  Field field = make_field(ovt ? "iso" : spec, domain);
  field.set_normalisation(o.normalisation);
  field.set_sampling(o.sampling);
  return field;
}

}  // namespace cvtmesh::cli
