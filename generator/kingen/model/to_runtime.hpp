// Turns the model IR into the runtime's numeric model, with parameters at given values.
#pragma once

#include "kingen/model/model.hpp"

#include <kingen/rt/model.hpp>

#include <map>
#include <string>

namespace kingen::model {

// The spec's parameter values with `overrides` (name -> value) applied; unknown names throw kingen::Error.
GiNaC::exmap parameter_values(const Model& model, const std::map<std::string, double>& overrides = {});

rt::Model to_runtime(const Model& model, const GiNaC::exmap& parameters);

}  // namespace kingen::model
