// Only with a generated/ to wrap (MPO_HAVE_GENERATED: the build links mpo_generated).
#ifdef MPO_HAVE_GENERATED
#include "backtoback/generated_steps.hpp"

#include <iterator>
#include <memory>
#include <stdexcept>

#include "experiments/generated_inputs.hpp"
#include "generated_includes.inc"

namespace mpo::verify {

namespace {


template <class State, class Inputs, class Outputs>
GeneratedStep make_step(const char* name, void (*init)(State*, const Inputs*), void (*step)(State*, const Inputs*, Outputs*),
                        void (*words)(const State*, int32_t*), int count, const int* attitude_q) {
  auto state = std::make_shared<State>();
  GeneratedStep g;
  g.name = name;
  g.state_bytes = sizeof(State);
  g.attitude_q.assign(attitude_q, attitude_q + sizeof(Outputs::attitude) / sizeof(Outputs::attitude[0]));
  g.init = [state, init](const SensorCounts& c) {
    const Inputs in = generated_inputs_of<Inputs>(c);
    init(state.get(), &in);
  };
  g.step = [state, step](const SensorCounts& c) {
    const Inputs in = generated_inputs_of<Inputs>(c);
    Outputs out;
    step(state.get(), &in, &out);
    std::vector<int32_t> result(std::begin(out.attitude), std::end(out.attitude));
    result.push_back(out.status);
    result.push_back(out.saturations);
    return result;
  };
  g.state_words = [state, words, count] {
    std::vector<int32_t> w(static_cast<size_t>(count));
    words(state.get(), w.data());
    return w;
  };
  g.counters = [state] {
    std::vector<uint16_t> c(std::begin(state->saturations), std::end(state->saturations));
    c.push_back(state->unexpected_overflows);
    return c;
  };
  return g;
}

}  // namespace

#define MPO_STEP_OF(NS) make_step(#NS, &NS::init, &NS::step, &NS::state_words, NS::state_count, NS::attitude_q)
#define MPO_GENERATED_CONFIGURATION(NS) MPO_STEP_OF(NS),
std::vector<GeneratedStep> generated_steps() {
  return {
#include "generated_configurations.inc"
  };
}
#undef MPO_GENERATED_CONFIGURATION

// Only the one asked for: a State for each of the others would be made and thrown away.
#define MPO_GENERATED_CONFIGURATION(NS) \
  if (name == #NS) return MPO_STEP_OF(NS);
GeneratedStep generated_step(const std::string& name) {
#include "generated_configurations.inc"
  throw std::runtime_error("configuration '" + name + "' is not compiled into this build");
}
#undef MPO_GENERATED_CONFIGURATION
#undef MPO_STEP_OF

}  // namespace mpo::verify

#endif  // MPO_HAVE_GENERATED
