// Every generated configuration wrapped as the firmware loop's Estimator, for the
// firmware-in-the-loop tests (target/loop/generated_estimator.hpp).
#pragma once

#include "generated_includes.inc"
#include "target/loop/generated_estimator.hpp"

#define MPO_GENERATED_CONFIGURATION(name) MPO_FIRMWARE_ESTIMATOR(name##_estimator, name)
#include "generated_configurations.inc"
#undef MPO_GENERATED_CONFIGURATION
