// Content checks of the off-screen figures (issue 4, "Reports"): colours where the layout
// says the data is and not where it is not, never exact pixels. Each figure test runs on
// every back end (skipped here when one is missing, failing under CI=true).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "plot/png_writer.hpp"
#include "plot/render_chart.hpp"
#include "plot/text.hpp"
#include "plot_test_support.hpp"

namespace mpo::plot {
namespace {

using test::color_near;
using test::count_color;
using test::count_dark;

constexpr Color red{220, 30, 30}, blue{30, 60, 220}, green{20, 170, 40};
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Series sine_series(Color color, const std::string& label, int n = 400) {
  Series s;
  s.label = label;
  s.color = color;
  s.line_width_px = 2;
  for (int i = 0; i < n; ++i) {
    s.x.push_back(10.0 * i / (n - 1));
    s.y.push_back(std::sin(s.x.back()));
  }
  return s;
}

LineFigure one_panel(Series s) {
  LineFigure f;
  f.title = "test figure";
  f.x_label = "time (s)";
  f.panels.push_back({"panel", "roll (deg)", {std::move(s)}, {}, {}, {}, false});
  return f;
}

// --- pure geometry and text: no renderer --------------------------------------------------

TEST(Ticks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  for (const Range r : {Range{0, 10}, Range{-0.013, 0.027}, Range{3.7, 1234.5}, Range{-1e-4, 1e-4}}) {
    const Ticks t = nice_ticks(r, 6);
    const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step)));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9) << t.step;
    ASSERT_GE(t.values.size(), 3u);
    ASSERT_LE(t.values.size(), 13u);
    EXPECT_GE(t.values.front(), r.lo - 1e-12);
    EXPECT_LE(t.values.back(), r.hi + 1e-12);
  }
  EXPECT_EQ(nice_ticks({0, 10}, 5).step, 2);
  EXPECT_EQ(nice_ticks({0, 1}, 2).values.size(), 3u);  // 0, 0.5, 1
}

TEST(Ticks, LabelsCarryTheDecimalsTheStepNeeds) {
  EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
  EXPECT_EQ(format_tick(-10, 5), "-10");
  EXPECT_EQ(format_tick(-1e-17, 0.1), "0.0");
  EXPECT_EQ(format_tick(2e6, 5e5), "2e+06");
}

TEST(Ticks, ZeroSpanIsWidenedAroundTheValue) {
  const Range r = padded_range(5, 5, 0.05);
  EXPECT_LT(r.lo, 5);
  EXPECT_GT(r.hi, 5);
  EXPECT_DOUBLE_EQ(r.lo + r.hi, 10);
  const Range zero = padded_range(0, 0, 0.05);
  EXPECT_LT(zero.lo, 0);
  EXPECT_GT(zero.hi, 0);
}

TEST(Clip, KeepsOnlyThePartsInsideTheArea) {
  const Rect area{0, 0, 10, 10};
  const auto parts = clip_polyline({-5, 5, 5, 5, 15, 5, 15, 8, 5, 8}, area);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_FLOAT_EQ(parts[0][0], 0);
  ASSERT_EQ(parts[0].size(), 6u);  // (0,5) (5,5) (10,5)
  EXPECT_FLOAT_EQ(parts[0][4], 10);
  EXPECT_FLOAT_EQ(parts[1][0], 10);
  EXPECT_FLOAT_EQ(parts[1][2], 5);
  EXPECT_TRUE(clip_polyline({20, 20, 30, 30}, area).empty());
}

TEST(Clip, DashesAlternateAlongTheLength) {
  const auto dashes = dash_polyline({0, 0, 100, 0}, 8, 4);
  ASSERT_EQ(dashes.size(), 9u);  // 0-8, 12-20, ..., 96-100
  EXPECT_FLOAT_EQ(dashes[1][0], 12);
  EXPECT_FLOAT_EQ(dashes[1][2], 20);
}

TEST(Text, MeasuresAndNamesAMissingFont) {
  Font& font = default_font();
  EXPECT_GT(font.measure("roll (deg)", 16).width, font.measure("roll", 16).width);
  EXPECT_GT(font.measure("x", 20).height(), font.measure("x", 10).height());
  try {
    Font missing("/nonexistent/NoSuchFont.ttf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/NoSuchFont.ttf"), std::string::npos) << e.what();
  }
}

TEST(Text, RotatedTextIsTallNotWide) {
  Image image{200, 200, std::vector<std::uint8_t>(200 * 200 * 4, 255)};
  default_font().draw(image, "rotated label", 100, 100, {16, {0, 0, 0}, Align::center, Align::center, true});
  EXPECT_GT(count_dark(image, 88, 40, 112, 160), 100);  // a tall column around the anchor
  EXPECT_EQ(count_dark(image, 0, 0, 200, 35), 0);       // nothing far above
  EXPECT_EQ(count_dark(image, 0, 90, 80, 110), 0);      // nor to the left, where horizontal text would be
}

TEST(Layout, RejectsInconsistentInputNamingIt) {
  LineFigure f = one_panel(sine_series(red, "sine"));
  f.panels[0].series[0].y.pop_back();
  EXPECT_THROW(layout(f), std::invalid_argument);
  LineFigure bad_range = one_panel(sine_series(red, "sine"));
  bad_range.panels[0].title = "pitch";
  bad_range.panels[0].y_min = 1;
  bad_range.panels[0].y_max = -1;
  try {
    layout(bad_range);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pitch"), std::string::npos) << e.what();
  }
  BarFigure bars;
  bars.labels = {"a", "b"};
  bars.values = {1};
  EXPECT_THROW(layout(bars), std::invalid_argument);
}

TEST(Layout, SymmetricAndFixedRanges) {
  LineFigure f = one_panel(sine_series(red, ""));
  for (double& y : f.panels[0].series[0].y) y = 0.2 + 0.5 * y;  // -0.3 .. 0.7
  f.panels[0].symmetric_y = true;
  const PanelGeometry g = layout(f).panels[0];
  EXPECT_DOUBLE_EQ(g.y.lo, -g.y.hi);
  EXPECT_GT(g.y.hi, 0.7);
  f.panels[0].symmetric_y = false;
  f.panels[0].y_min = -2;
  f.panels[0].y_max = 3;
  const PanelGeometry fixed = layout(f).panels[0];
  EXPECT_EQ(fixed.y.lo, -2);
  EXPECT_EQ(fixed.y.hi, 3);
}

// --- renderers ----------------------------------------------------------------------------

class PlotBackEnd : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string why;
    renderer_ = test::renderer_or_skip(GetParam(), why);
    if (!renderer_) GTEST_SKIP() << GetParam() << " is not available here: " << why;
  }
  Renderer& renderer() { return *renderer_; }

 private:
  std::unique_ptr<Renderer> renderer_;
};

TEST_P(PlotBackEnd, DrawsPrimitivesWithTheOriginTopLeft) {
  renderer().begin(100, 60, {255, 255, 255});
  renderer().rectangle(10, 5, 30, 15, red);
  renderer().polyline({50, 40, 90, 40}, blue, 3);
  const Image image = renderer().finish();
  ASSERT_EQ(image.width, 100);
  ASSERT_EQ(image.height, 60);
  EXPECT_EQ(count_color(image, 10, 5, 30, 15, red, 0), 200);  // exactly the rectangle
  EXPECT_EQ(count_color(image, 0, 0, 100, 60, red, 0), 200);
  EXPECT_TRUE(color_near(image, 70, 40, blue, 0));
  EXPECT_FALSE(color_near(image, 70, 20, blue, 5));
  EXPECT_FALSE(color_near(image, 20, 50, red, 5));  // not flipped upside down
  EXPECT_NE(renderer().name().find("OpenGL"), std::string::npos) << renderer().name();
}

TEST_P(PlotBackEnd, SineCurveFollowsTheData) {
  const LineFigure f = one_panel(sine_series(red, "sine"));
  const Image image = render(f, renderer());
  const PanelGeometry g = layout(f).panels[0];
  ASSERT_EQ(image.height, layout(f).height);
  EXPECT_GT(test::count_non_background(image), 5000);
  int on = 0, off = 0;
  for (double x = 0.3; x < 10; x += 0.37) {
    if (g.legend && g.legend->contains(g.x_px(x), g.y_px(std::sin(x)))) continue;
    on += color_near(image, g.x_px(x), g.y_px(std::sin(x)), red, 2);
    // The mirror image of the curve: far from it wherever |sin x| is not small.
    if (std::abs(std::sin(x)) > 0.3) off += color_near(image, g.x_px(x), g.y_px(-std::sin(x)), red, 2);
  }
  EXPECT_GE(on, 22);
  EXPECT_EQ(off, 0);
}

TEST_P(PlotBackEnd, TickLabelsAxesAndLegend) {
  const LineFigure f = one_panel(sine_series(green, "estimate"));
  const Image image = render(f, renderer());
  const PanelGeometry g = layout(f).panels[0];
  const int left = static_cast<int>(g.plot.left), top = static_cast<int>(g.plot.top);
  const int bottom = static_cast<int>(g.plot.bottom), right = static_cast<int>(g.plot.right);
  EXPECT_GT(count_dark(image, 30, top, left - 6, bottom), 150);          // y tick labels
  EXPECT_GT(count_dark(image, left, bottom + 6, right, bottom + 26), 150);  // x tick labels
  EXPECT_GT(count_dark(image, 0, top, 30, bottom), 100);                 // rotated y label
  EXPECT_EQ(count_dark(image, right + 8, 0, image.width, image.height), 0);  // right margin empty
  EXPECT_GT(count_dark(image, left - 1, top, left, bottom), bottom - top - 4);  // the axis line
  ASSERT_TRUE(g.legend);
  const Rect& l = *g.legend;
  EXPECT_GT(count_color(image, int(l.left), int(l.top), int(l.left + 45), int(l.bottom), green, 30), 30);
  EXPECT_GT(count_dark(image, int(l.left + 40), int(l.top), int(l.right), int(l.bottom)), 60);
  // Unlabelled: no legend, and no swatch where it was.
  LineFigure unlabelled = f;
  unlabelled.panels[0].series[0].label.clear();
  EXPECT_FALSE(layout(unlabelled).panels[0].legend);
}

TEST_P(PlotBackEnd, NanGapLeavesNoCurve) {
  Series s = sine_series(blue, "");
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (s.x[i] > 4 && s.x[i] < 6) s.y[i] = nan;
  const LineFigure f = one_panel(s);
  const Image image = render(f, renderer());
  const PanelGeometry g = layout(f).panels[0];
  const int top = int(g.plot.top), bottom = int(g.plot.bottom);
  EXPECT_EQ(count_color(image, int(g.x_px(4.2)), top, int(g.x_px(5.8)), bottom, blue), 0);
  EXPECT_GT(count_color(image, int(g.x_px(2)), top, int(g.x_px(3.5)), bottom, blue), 20);
  EXPECT_GT(count_color(image, int(g.x_px(6.5)), top, int(g.x_px(8)), bottom, blue), 20);
}

TEST_P(PlotBackEnd, FixedRangeClipsToThePlotArea) {
  LineFigure f = one_panel(sine_series(blue, ""));
  f.panels[0].y_min = -0.5;
  f.panels[0].y_max = 0.5;
  const Image image = render(f, renderer());
  const PanelGeometry g = layout(f).panels[0];
  EXPECT_EQ(count_color(image, 0, 0, image.width, int(g.plot.top) - 1, blue), 0);
  EXPECT_EQ(count_color(image, 0, int(g.plot.bottom) + 2, image.width, image.height, blue), 0);
  EXPECT_TRUE(color_near(image, g.x_px(M_PI), g.y_px(0), blue, 2));
}

TEST_P(PlotBackEnd, ReferenceLineIsDashedAndLabelled) {
  LineFigure f = one_panel(sine_series(blue, ""));
  f.panels[0].reference_lines.push_back({"limit", 0.8, red});
  const Image image = render(f, renderer());
  const PanelGeometry g = layout(f).panels[0];
  const int row = int(g.y_px(0.8));
  int lit = 0, dark_gap = 0;
  for (int x = int(g.plot.left) + 2; x < int(g.plot.right) - 60; ++x) {
    if (count_color(image, x, row - 1, x + 1, row + 2, red, 60) > 0) ++lit; else ++dark_gap;
  }
  EXPECT_GT(lit, 300);      // mostly drawn ...
  EXPECT_GT(dark_gap, 150); // ... with gaps: dashed
  EXPECT_GT(count_color(image, int(g.plot.right) - 60, row - 20, int(g.plot.right), row - 2, red, 60), 10);  // label
}

TEST_P(PlotBackEnd, ConstantEmptyAndPointsPanels) {
  LineFigure f;
  Series flat;
  flat.color = red;
  flat.line_width_px = 2;
  flat.x = {0, 1, 2, 3};
  flat.y = {5, 5, 5, 5};
  Series dots = flat;
  dots.color = blue;
  dots.points = true;
  dots.y = {1, 2, 3, 4};
  f.panels = {{"constant", "", {flat}, {}, {}, {}, false}, {"empty", "", {Series{}}, {}, {}, {}, false},
              {"points", "", {dots}, {}, {}, {}, false}};
  const Image image = render(f, renderer());
  const LineLayout l = layout(f);
  const PanelGeometry& c = l.panels[0];
  EXPECT_NEAR(c.y_px(5), (c.plot.top + c.plot.bottom) / 2, 1);
  EXPECT_TRUE(color_near(image, c.x_px(1.5), c.y_px(5), red, 1));
  const PanelGeometry& e = l.panels[1];
  EXPECT_TRUE(e.empty);
  EXPECT_GT(count_dark(image, int(e.plot.left + 200), int(e.plot.top + 30), int(e.plot.right - 200), int(e.plot.bottom - 30)) +
                count_color(image, 0, int(e.plot.top + 30), image.width, int(e.plot.bottom - 30), {120, 120, 120}, 20),
            30);  // "no data"
  const PanelGeometry& p = l.panels[2];
  EXPECT_TRUE(color_near(image, p.x_px(2), p.y_px(3), blue, 1));
  EXPECT_FALSE(color_near(image, p.x_px(2.5), p.y_px(3.5), blue, 2));  // markers, no line between
}

TEST_P(PlotBackEnd, HundredThousandPoints) {
  const LineFigure f = one_panel(sine_series(red, "sine", 100000));
  const Image image = render(f, renderer());
  const PanelGeometry g = layout(f).panels[0];
  EXPECT_TRUE(color_near(image, g.x_px(M_PI / 2), g.y_px(1), red, 2));
  EXPECT_FALSE(color_near(image, g.x_px(M_PI / 2), g.y_px(-1), red, 3));
}

TEST_P(PlotBackEnd, BarsReachTheirValues) {
  BarFigure f;
  f.title = "headroom";
  f.x_label = "headroom (bits)";
  f.labels = {"roll", "pitch", "heading"};
  f.values = {3, 7.5, 1};
  f.colors = {green, green, green};
  f.reference_lines.push_back({"minimum", 2, red});
  const Image image = render(f, renderer());
  const BarLayout g = layout(f);
  for (std::size_t i = 0; i < 3; ++i) {
    const float y = g.row_center(i);
    EXPECT_TRUE(color_near(image, g.x_px(f.values[i]) - 2, y, green, 0)) << i;
    EXPECT_FALSE(color_near(image, g.x_px(f.values[i]) + 4, y, green, 1)) << i;
  }
  EXPECT_GT(count_dark(image, 0, int(g.row_center(1)) - 6, int(g.plot.left) - 4, int(g.row_center(1)) + 6), 20);  // label
  EXPECT_GT(count_dark(image, int(g.plot.left), int(g.plot.bottom) + 6, int(g.plot.right), int(g.plot.bottom) + 26), 80);
  const int x = int(g.x_px(2));
  EXPECT_GT(count_color(image, x - 1, int(g.plot.top), x + 2, int(g.plot.bottom), red, 60), 10);  // the reference
}

TEST_P(PlotBackEnd, PngRoundTripAndBadPath) {
  const LineFigure f = one_panel(sine_series(red, "sine"));
  test::TempDir dir;
  const auto png = dir.path() / "figure.png";
  write_png(f, renderer(), png);
  const Image back = test::read_png(png);
  const Image direct = render(f, renderer());
  EXPECT_EQ(back.width, direct.width);
  EXPECT_EQ(back.height, direct.height);
  EXPECT_TRUE(back.rgba == direct.rgba);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "figure.png.tmp"));

  const auto bad = dir.path() / "missing_folder" / "figure.png";
  try {
    write_png(f, renderer(), bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "missing_folder"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);  // only figure.png
}

INSTANTIATE_TEST_SUITE_P(BackEnds, PlotBackEnd, ::testing::Values("osmesa", "egl"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

// --- both back ends, one figure -----------------------------------------------------------

TEST(PlotBackEnds, DrawTheSameFigure) {
  std::string why_osmesa, why_egl;
  auto osmesa = test::renderer_or_skip("osmesa", why_osmesa);
  auto egl = test::renderer_or_skip("egl", why_egl);
  if (!osmesa || !egl) GTEST_SKIP() << "needs both back ends: " << why_osmesa << why_egl;
  LineFigure f = one_panel(sine_series(red, "sine"));
  f.panels.push_back(f.panels[0]);
  f.panels[1].series[0].dashed = true;
  const Image a = render(f, *osmesa), b = render(f, *egl);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k)
      if (std::abs(a.rgba[i + k] - b.rgba[i + k]) > 24) { ++differ; break; }
  EXPECT_LT(differ, a.rgba.size() / 4 / 1000) << osmesa->name() << " vs " << egl->name();
  // The comparison can fail: a figure with the curve elsewhere differs in many pixels.
  LineFigure moved = f;
  for (double& y : moved.panels[0].series[0].y) y = -y;
  const Image c = render(moved, *egl);
  std::size_t differ_moved = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) differ_moved += a.rgba[i + 1] != c.rgba[i + 1];
  EXPECT_GT(differ_moved, a.rgba.size() / 4 / 1000);
}

TEST(PlotBackEnds, EnvironmentForcesOneAndRejectsUnknown) {
  const char* saved = std::getenv("MPO_RENDERER");
  const std::string restore = saved ? saved : "";
  for (const std::string& name : compiled_back_ends()) {
    setenv("MPO_RENDERER", name.c_str(), 1);
    std::string why;
    if (!test::renderer_or_skip(name, why)) continue;
    const auto r = make_renderer();
    EXPECT_EQ(r->name().rfind(name == "osmesa" ? "OSMesa" : "EGL", 0), 0u) << r->name();
  }
  setenv("MPO_RENDERER", "vulkan", 1);
  try {
    make_renderer();
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vulkan"), std::string::npos) << e.what();
  }
  if (saved) setenv("MPO_RENDERER", restore.c_str(), 1); else unsetenv("MPO_RENDERER");
}

}  // namespace
}  // namespace mpo::plot
