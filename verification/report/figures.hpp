// The report's figures, built from the results (what to draw, not how): per selected run
// the attitude against truth, its error and fixed minus double; per log with truth one
// overview of every estimator's error; per configuration the Q-format headroom.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "plot/chart.hpp"

namespace mpo::report {

struct FigureFile {
  std::string file;           // relative to the report folder: "figures/<...>.png"
  std::string caption;        // one line under the image (also its alt text)
  std::string configuration;  // empty for per-log figures
  std::string log;            // empty for per-configuration figures
  std::variant<plot::LineFigure, plot::BarFigure> figure;
};

// A full run has ~20 configurations x ~10 logs; three figures for each would bury the
// ones that matter. Detailed run figures go first to runs with a failing check, then to the
// synthetic and edge logs, then to runs with a warning, up to max_detail_runs.
struct FigurePolicy {
  std::size_t max_detail_runs = 40;
  std::size_t headroom_tightest = 24;  // non-state signals shown besides the states
  double quantization_bound_deg = 0.01;  // drawn on the fixed-minus-double panels
};

std::vector<FigureFile> build_figures(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                                      const FigurePolicy& policy = {});

// Letters, digits, '.', '-' and '_' only: the name can be a file name and a URL.
std::string file_safe(const std::string& name);

}  // namespace mpo::report
