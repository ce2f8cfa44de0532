// The generator's inputs from this source tree: one definition, so that `mpo verify`
// generates an external configuration exactly as `mpo generate` writes it (issue 17).
#pragma once

#include "codegen/generate/generator.hpp"

namespace mpo::cli {

codegen::GeneratorInputs project_generator_inputs();

}  // namespace mpo::cli
