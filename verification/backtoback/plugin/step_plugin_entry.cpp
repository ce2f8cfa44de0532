// The entry of a configuration's shared object (issue 17), compiled by `mpo verify` with
// -D MPO_PLUGIN_NAMESPACE=<configuration> and -include <configuration>/<configuration>.hpp
// beside the generated .cpp: it wraps that namespace's init/step/state_words in the table
// of step_plugin_abi.hpp, doing what generated_steps.cpp's make_step does for the
// configurations compiled into mpo. Not part of any CMake target (the backtoback glob does
// not reach this folder): it is built only at run time, for one configuration at a time.
#include "backtoback/plugin/step_plugin_abi.hpp"
#include "experiments/generated_inputs.hpp"

#ifndef MPO_PLUGIN_NAMESPACE
#error "build with -DMPO_PLUGIN_NAMESPACE=<configuration> and -include <configuration>/<configuration>.hpp"
#endif

#define MPO_PLUGIN_TEXT(x) #x
#define MPO_PLUGIN_STRING(x) MPO_PLUGIN_TEXT(x)

namespace {

namespace generated = MPO_PLUGIN_NAMESPACE;
using State = generated::State;

constexpr int kAttitudeCount = static_cast<int>(sizeof(generated::Outputs::attitude) / sizeof(generated::Outputs::attitude[0]));
constexpr int kSaturationCount = static_cast<int>(sizeof(State::saturations) / sizeof(State::saturations[0]));

State* state_of(void* s) { return static_cast<State*>(s); }
const State* state_of(const void* s) { return static_cast<const State*>(s); }

void* create() { return new State(); }  // value-initialized, as make_shared<State>() in make_step

void destroy(void* s) { delete state_of(s); }

void init(void* s, const mpo::SensorCounts* counts) {
  const generated::Inputs in = mpo::generated_inputs_of<generated::Inputs>(*counts);
  generated::init(state_of(s), &in);
}

void step(void* s, const mpo::SensorCounts* counts, int32_t* words) {
  const generated::Inputs in = mpo::generated_inputs_of<generated::Inputs>(*counts);
  generated::Outputs out;
  generated::step(state_of(s), &in, &out);
  for (int i = 0; i < kAttitudeCount; ++i) words[i] = out.attitude[i];
  words[kAttitudeCount] = out.status;
  words[kAttitudeCount + 1] = out.saturations;
}

void state_words(const void* s, int32_t* words) { generated::state_words(state_of(s), words); }

void counters(const void* s, uint16_t* c) {
  const State* state = state_of(s);
  for (int i = 0; i < kSaturationCount; ++i) c[i] = state->saturations[i];
  c[kSaturationCount] = state->unexpected_overflows;
}

const mpo::verify::plugin::StepTable kTable = {
    mpo::verify::plugin::kAbiVersion, sizeof(mpo::SensorCounts), MPO_PLUGIN_STRING(MPO_PLUGIN_NAMESPACE), sizeof(State),
    generated::state_count, kAttitudeCount, generated::attitude_q, kSaturationCount + 1, &create, &destroy, &init, &step,
    &state_words, &counters};

}  // namespace

// The object is built with -fvisibility=hidden: this is its only exported symbol.
extern "C" __attribute__((visibility("default"))) const mpo::verify::plugin::StepTable* mpo_step_plugin_table() {
  return &kTable;
}
