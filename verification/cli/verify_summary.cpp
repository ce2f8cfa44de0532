#ifdef MPO_HAVE_GENERATED
#include "verify_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mpo::cli {

namespace {

std::string format(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void print_runs(const verify::VerifyRun& run, std::ostream& out) {
  for (const verify::RunResult& r : run.runs) {
    out << r.configuration << " on " << r.log << ": " << (r.bit_exact ? "bit-exact" : "MISMATCH " + r.mismatch_message);
    for (int a = 0; a < 3; ++a) out << format(" %.2e", r.angle[a].max_abs_deg) << format("/%.2e", r.angle[a].rms_deg);
    out << " sat " << r.saturations << " ovf " << r.unexpected_overflows << " oor " << r.out_of_range_signals
        << format(" sps %.0f", r.samples_per_second[0]) << format("/%.0f", r.samples_per_second[1])
        << format("/%.0f", r.samples_per_second[2]) << "\n";
  }
}

}  // namespace

std::vector<std::string> report_and_summarize(const verify::VerifyRun& run, const std::string&, std::ostream& out) {
  print_runs(run, out);
  out << format("%.1f s\n", run.wall_seconds);
  std::vector<std::string> failing;
  for (const verify::RunResult& r : run.runs)
    if (!r.bit_exact) failing.push_back("bit_exact (" + r.configuration + " on " + r.log + ")");
  return failing;
}

}  // namespace mpo::cli
#endif  // MPO_HAVE_GENERATED
