#include "report_writer.hpp"

#include "fixture.hpp"
#include "report/verdicts.hpp"
#include "report/write_report.hpp"

namespace mpo::report::test {

std::unique_ptr<plot::Renderer> try_renderer(std::string& why) {
  try {
    return plot::make_renderer();
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
}

void write_fixture_report(const std::filesystem::path& dir, plot::Renderer& renderer) {
  const auto run = make_fixture();
  const auto thresholds = load_thresholds(default_thresholds_file());
  const auto checks = evaluate_checks(run, thresholds);
  write_report(run, checks, thresholds, collect_provenance(run, MPO_REPORT_SOURCE_DIR, thresholds, &renderer), dir, renderer);
}

std::vector<std::string> leftovers(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  const std::string stem = dir.filename().string();
  for (const auto& entry : std::filesystem::directory_iterator(dir.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(stem + ".tmp-", 0) == 0 || name.rfind(stem + ".old-", 0) == 0) found.push_back(name);
  }
  return found;
}

}  // namespace mpo::report::test
