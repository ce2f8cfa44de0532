// Opens the report in headless Chromium: every <img> must load (naturalWidth > 0) and the
// verdicts must be on the page. check.html (in the test's temp folder, not in the report)
// loads index.html in an iframe and writes what it found into its own DOM, which
// --dump-dom prints.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "fixture.hpp"
#include "report_writer.hpp"

namespace mpo::report {
namespace {

namespace fs = std::filesystem;

const char* const kCheckPage = R"(<!DOCTYPE html><html><body><pre id="result">pending</pre>
<iframe id="report" src="report/index.html" width="1200" height="900"></iframe>
<script>
document.getElementById('report').onload = function () {
  var out = [];
  var d = this.contentDocument;
  if (!d) { out.push('no access to the report'); } else {
    var broken = [];
    for (var i = 0; i < d.images.length; i++) {
      var img = d.images[i];
      if (!(img.complete && img.naturalWidth > 0)) broken.push(img.getAttribute('src'));
    }
    out.push('images=' + d.images.length, 'broken=' + broken.join(','));
    var text = d.body.innerText;
    ['Overall verdict: fail', 'bit_exact [ekf_euler_test / uav]',
     'quantization_max [mpo_quat_test_tuned / 02_undisturbed_slow_rotation_B]', 'MISMATCH', 'bit-exact']
      .forEach(function (t) { out.push((text.indexOf(t) >= 0 ? 'present=' : 'absent=') + t); });
  }
  document.getElementById('result').textContent = 'RESULT|' + out.join('|') + '|END';
};
</script></body></html>
)";

bool on_ci() { return std::getenv("CI") != nullptr && std::string(std::getenv("CI")) == "true"; }

bool have_chromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// The RESULT|...|END line check.html wrote, or the whole output when it is missing.
std::string browse(const fs::path& root) {
  const std::string command = "chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files "
                              "--virtual-time-budget=5000 --user-data-dir='" + (root / "profile").string() +
                              "' --dump-dom 'file://" + (root / "check.html").string() + "' 2>/dev/null";
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
    pclose(pipe);
  }
  const auto begin = out.find("RESULT|"), end = out.find("|END");
  return begin == std::string::npos || end == std::string::npos ? out : out.substr(begin, end + 4 - begin);
}

struct Chromium : ::testing::Test {
  test::TempDir temp;
  std::unique_ptr<plot::Renderer> renderer;
  void SetUp() override {
    std::string why;
    if (!have_chromium()) {
      if (on_ci()) FAIL() << "chromium is missing (Debian package chromium, .ci/debian-packages.txt)";
      GTEST_SKIP() << "chromium is not installed here";
    }
    renderer = test::try_renderer(why);
    if (!renderer) {
      if (on_ci()) FAIL() << why;
      GTEST_SKIP() << why;
    }
    test::write_fixture_report(temp.path() / "report", *renderer);
    std::ofstream(temp.path() / "check.html") << kCheckPage;
  }
};

TEST_F(Chromium, EveryImageLoadsAndTheVerdictsArePresent) {
  const std::string result = browse(temp.path());
  EXPECT_NE(result.find("|images=16|broken=|"), std::string::npos) << result;
  EXPECT_EQ(result.find("absent="), std::string::npos) << result;
  EXPECT_NE(result.find("present=Overall verdict: fail"), std::string::npos) << result;
}

TEST_F(Chromium, AMissingImageIsReported) {
  const fs::path gone = temp.path() / "report" / "figures" / "uav.overview.png";
  ASSERT_TRUE(fs::remove(gone));
  const std::string result = browse(temp.path());
  EXPECT_NE(result.find("|images=16|broken=figures/uav.overview.png|"), std::string::npos) << result;
}

}  // namespace
}  // namespace mpo::report
