// Writing the fixture's report in the tests: the real off-screen renderer, and one that
// fails, to show that a failed write leaves the previous report as it was.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "plot/renderer.hpp"

namespace mpo::report::test {

// plot::make_renderer(), or null with `why` set when no back end works here.
std::unique_ptr<plot::Renderer> try_renderer(std::string& why);

// Writes the fixture's report (evaluated with the committed thresholds) to dir.
void write_fixture_report(const std::filesystem::path& dir, plot::Renderer& renderer);

// A renderer whose every frame fails.
class FailingRenderer : public plot::Renderer {
 public:
  std::string name() const override { return "failing"; }
  void begin(int, int, plot::Color) override { throw std::runtime_error("renderer failed on purpose"); }
  void polyline(const std::vector<float>&, plot::Color, float) override {}
  void rectangle(float, float, float, float, plot::Color) override {}
  plot::Image finish() override { return {}; }
};

// Folders beside dir whose names start with dir's name and ".tmp-" or ".old-".
std::vector<std::string> leftovers(const std::filesystem::path& dir);

}  // namespace mpo::report::test
