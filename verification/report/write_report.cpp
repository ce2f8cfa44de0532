#include "report/write_report.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "plot/render_chart.hpp"
#include "report/html_report.hpp"
#include "report/summary_json.hpp"

namespace mpo::report {
namespace fs = std::filesystem;
namespace {

// A new, empty folder "<dir><suffix>XXXXXX" beside dir.
fs::path make_sibling(const fs::path& dir, const std::string& suffix) {
  std::string pattern = dir.string() + suffix + "XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error(pattern + ": cannot create the report's temporary folder: " + std::strerror(errno));
  return pattern;
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

void render_figures(const std::vector<FigureFile>& figures, const fs::path& root, plot::Renderer& renderer) {
  fs::create_directory(root / "figures");
  for (const auto& f : figures)
    std::visit([&](const auto& figure) { plot::write_png(figure, renderer, root / f.file); }, f.figure);
}

void write_contents(const verify::VerifyRun& run, const std::vector<verify::Check>& checks, const Thresholds& thresholds,
                    const Provenance& provenance, const fs::path& root, plot::Renderer& renderer,
                    const FigurePolicy& policy) {
  const auto figures = build_figures(run, checks, policy);
  render_figures(figures, root, renderer);
  write_text(root / "summary.json", summary_json(run, checks, thresholds, provenance).dump(2) + "\n");
  write_text(root / "index.html", html_report(run, checks, thresholds, provenance, figures));
}

// Moves the finished folder to dir: the old report aside first, back again if the move fails.
void swap_in(const fs::path& fresh, const fs::path& dir) {
  if (fs::exists(dir) && !fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": exists and is not a folder");
  if (!fs::exists(dir)) {
    fs::rename(fresh, dir);
    return;
  }
  const fs::path old = make_sibling(dir, ".old-");
  fs::rename(dir, old);  // rename(2) replaces the empty folder mkdtemp made
  try {
    fs::rename(fresh, dir);
  } catch (...) {
    fs::rename(old, dir);
    throw;
  }
  std::error_code ignored;
  fs::remove_all(old, ignored);
}

}  // namespace

void write_report(const verify::VerifyRun& run, const std::vector<verify::Check>& checks, const Thresholds& thresholds,
                  const Provenance& provenance, const fs::path& dir, plot::Renderer& renderer, const FigurePolicy& policy) {
  const fs::path target = dir.has_filename() ? dir : dir.parent_path();  // "reports/x/" names "reports/x"
  std::error_code ignored;  // reports/ is not committed: make it; if that fails, mkdtemp says why
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ignored);
  const fs::path fresh = make_sibling(target, ".tmp-");
  try {
    // mkdtemp makes the folder private; a report is for reading by others.
    fs::permissions(fresh, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                               fs::perms::others_read | fs::perms::others_exec);
    write_contents(run, checks, thresholds, provenance, fresh, renderer, policy);
    swap_in(fresh, target);
  } catch (const std::exception& e) {
    fs::remove_all(fresh, ignored);
    throw std::runtime_error(target.string() + ": report not written: " + e.what());
  }
}

}  // namespace mpo::report
