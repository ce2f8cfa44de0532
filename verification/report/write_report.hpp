// The report's entry point: DIR/index.html, DIR/summary.json, DIR/figures/*.png, written
// into DIR.tmp-XXXXXX beside DIR and then swapped in, so a failed run never leaves a
// half-written report nor destroys the previous one.
#pragma once

#include <filesystem>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "plot/renderer.hpp"
#include "report/figures.hpp"
#include "report/provenance.hpp"
#include "report/thresholds.hpp"

namespace mpo::report {

// Throws std::runtime_error naming the path on failure; DIR is then as it was.
void write_report(const verify::VerifyRun& run, const std::vector<verify::Check>& checks, const Thresholds& thresholds,
                  const Provenance& provenance,
                  const std::filesystem::path& dir, plot::Renderer& renderer, const FigurePolicy& policy = {});

}  // namespace mpo::report
