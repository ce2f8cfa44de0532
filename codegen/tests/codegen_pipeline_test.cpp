// The generator's pipeline on small graphs: CSE, folding and dead-code removal; ranges
// and formats; the bit-true model against double; and the emitted C++03 compiled by the
// host compiler against the bit-true model, word for word.
#include <gtest/gtest.h>

#include <tuple>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "codegen/bittrue/bit_true_model.hpp"
#include "codegen/emit/function_emitter.hpp"
#include "codegen/ir/evaluate_double.hpp"
#include "codegen/qformat/formats.hpp"
#include "codegen/ranges/range_analysis.hpp"

using namespace mpo::ir;

TEST(Graph, EqualSubexpressionsAreOneNode) {
  Graph g;
  const int x = g.input("x", {-10, 10});
  const int y = g.input("y", {-10, 10});
  EXPECT_EQ(g.mul(x, y), g.mul(y, x));
  EXPECT_EQ(g.add(g.mul(x, y), x), g.add(x, g.mul(y, x)));
  EXPECT_EQ(g.input("x", {-10, 10}), x);
  EXPECT_NE(g.sub(x, y), g.sub(y, x));
}

TEST(Graph, ConstantsFoldAndIdentitiesVanish) {
  Graph g;
  const int x = g.input("x", {-10, 10});
  const int c = g.mul(g.constant(2.0), g.add(g.constant(3.0), g.constant(4.0)));
  ASSERT_TRUE(g.is_constant(c));
  EXPECT_EQ(g.constant_value(c), 14.0);
  EXPECT_EQ(g.mul(x, g.constant(1.0)), x);
  EXPECT_EQ(g.add(x, g.constant(0.0)), x);
  EXPECT_TRUE(g.is_constant(g.mul(x, g.constant(0.0))));
  EXPECT_EQ(g.sub(x, x), g.constant(0.0));
  EXPECT_EQ(g.neg(g.neg(x)), x);
  EXPECT_TRUE(g.is_constant(g.sqrt(g.constant(16.0))));
}

TEST(Graph, DeadNodesAreNotLive) {
  Graph g;
  const int x = g.input("x", {-10, 10});
  const int dead = g.mul(x, x);
  const int used = g.add(x, g.constant(1.0));
  g.output("y", used);
  const std::vector<int> live = g.live_nodes();
  EXPECT_EQ(std::count(live.begin(), live.end(), dead), 0);
  EXPECT_EQ(std::count(live.begin(), live.end(), used), 1);
}

TEST(Ranges, IntervalsPropagateAndUnboundedNeedsAProfile) {
  Graph g;
  const int x = g.input("x", {-2, 3});
  const int y = g.input("y", {1, 4});
  g.output("p", g.mul(x, y));
  g.output("q", g.div(x, y));
  const auto r = analyse_ranges(g);
  EXPECT_EQ(r[static_cast<size_t>(g.mul(x, y))].range.lo, -8.0);
  EXPECT_EQ(r[static_cast<size_t>(g.mul(x, y))].range.hi, 12.0);
  EXPECT_EQ(r[static_cast<size_t>(g.div(x, y))].range.lo, -2.0);
  EXPECT_EQ(r[static_cast<size_t>(g.div(x, y))].range.hi, 3.0);

  Graph h;
  const int a = h.input("a", {-1, 1});
  const int b = h.input("b", {-1, 1});
  const int q = h.div(a, b);
  h.output("q", q);
  EXPECT_THROW(analyse_ranges(h), std::runtime_error);
  const auto profiled = analyse_ranges(h, {{label_of(h, q), Interval{-50, 50}}});
  EXPECT_EQ(profiled[static_cast<size_t>(q)].source, RangeSource::profile);
}

TEST(Formats, FractionBitsKeepTheHeadroom) {
  // magnitude 1 with 1 bit of headroom: 2 < 2^(31-n) -> n = 29; 1000 -> 2000 < 2^11 -> n = 20.
  EXPECT_EQ(fraction_bits_for(1.0, 1, -16, 60), 29);
  EXPECT_EQ(fraction_bits_for(0.999, 1, -16, 60), 30);
  EXPECT_EQ(fraction_bits_for(1000.0, 1, -16, 60), 20);
  EXPECT_EQ(fraction_bits_for(1000.0, 3, -16, 60), 18);
  for (double m : {1e-6, 0.3, 7.0, 12345.0, 3e6})
    for (int h : {1, 2, 4}) {
      const int n = fraction_bits_for(m, h, -16, 60);
      EXPECT_LT(std::ldexp(m, h), std::ldexp(1.0, 31 - n)) << m << " " << h;
      EXPECT_GE(std::ldexp(m, h), std::ldexp(1.0, 30 - n)) << m << " " << h;
    }
}

namespace {

// A small step: scale two sensor counts to SI, the norm and a normalized component, a
// clamped leaky integrator state, a gate and a select.
struct SmallStep {
  Graph g;
  SmallStep() {
    const double lsb = 8.7266462599716e-4;  // 0.05 deg/s in rad/s
    const int cx = g.input("cx", {-6000, 6000});
    const int cy = g.input("cy", {-6000, 6000});
    const int ok = g.flag_input("ok");
    const int x = g.mul(cx, g.constant(lsb));
    const int y = g.mul(cy, g.constant(lsb));
    const int norm = g.sqrt(g.add(g.mul(x, x), g.mul(y, y)));
    const int ux = g.div(x, g.clamp(norm, Interval{1e-3, 10.0}));
    const int s = g.state("s", {-2.0, 2.0});
    const int next = g.clamp(g.add(g.mul(s, g.constant(0.98)), g.mul(x, g.constant(0.02))), Interval{-2.0, 2.0});
    const int gate = g.logical_and(ok, g.less(norm, g.constant(4.0)));
    g.output("norm", norm);
    g.output("ux", ux);
    g.output("gated", g.select(gate, ux, g.constant(0.0)));
    g.state_update("s", next);
  }
};

}  // namespace

TEST(BitTrue, SmallStepTracksDouble) {
  SmallStep step;
  const auto ranges = analyse_ranges(step.g);
  const FixedFormats formats = choose_formats(step.g, ranges, FixedPointOptions{});
  BitTrueModel model(step.g, formats);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> count(-6000, 6000);
  std::vector<uint16_t> sat(model.counter_count(), 0);
  std::vector<int32_t> state{0};
  double s_double = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const int cx = count(rng), cy = count(rng);
    const auto r = model.step({cx, cy, 1}, state, sat);
    const auto d = evaluate_double(step.g, {{"cx", cx}, {"cy", cy}, {"ok", 1.0}}, {{"s", s_double}});
    for (size_t o = 0; o < step.g.outputs().size(); ++o) {
      const int id = step.g.outputs()[o].second;
      const int n = formats.nodes[static_cast<size_t>(id)].n;
      const double fixed = std::ldexp(static_cast<double>(r.outputs[o]), -n);
      // Within a few LSBs of the output's format (the interval of x / clamp(norm) is wide,
      // so ux gets IQ17: the price of interval bounds, visible here) plus what the inputs'
      // rounding propagates: x^2 + y^2 carries IQ25 rounding (3e-8), which the square root
      // amplifies by 1 / (2 norm), up to 1e-6 near the smallest norms drawn here.
      EXPECT_NEAR(fixed, d.outputs.at(step.g.outputs()[o].first), 4.0 * std::ldexp(1.0, -n) + 1e-6)
          << step.g.outputs()[o].first << " at " << k;
    }
    state = r.next_states;
    s_double = d.next_states.at("s");
  }
  EXPECT_EQ(sat.back(), 0) << "no unexpected overflow";
}

// The root of a sum of products is taken from the exact 64-bit sum (Op::norm): a vector
// that is short against its interval keeps its bits. Here |v| = 0.05 while v's components
// span +-1600 (counts times 0.05): the sum of squares spans 7.7e6, a word of IQ7 whose LSB
// (0.0078) is above the true 0.0025, so sqrt of the rounded sum would be 0.
TEST(BitTrue, NormOfAShortVectorKeepsItsBits) {
  Graph g;
  std::vector<int> v;
  for (const char* name : {"x", "y", "z"}) v.push_back(g.mul(g.constant(0.05), g.input(name, {-32000, 32000})));
  const int sum = g.dot({DotTerm{v[0], v[0], false}, DotTerm{v[1], v[1], false}, DotTerm{v[2], v[2], false}});
  const int norm = g.sqrt(sum);
  ASSERT_EQ(g.node(norm).op, Op::norm);
  g.output("norm", norm);
  const FixedFormats formats = choose_formats(g, analyse_ranges(g), FixedPointOptions{});
  const int n = formats.nodes[static_cast<size_t>(norm)].n;
  BitTrueModel model(g, formats);
  std::vector<uint16_t> sat(model.counter_count(), 0);
  for (const auto& [x, y, z, want] : std::vector<std::tuple<int, int, int, double>>{
           {1, 0, 0, 0.05}, {0, -1, 1, 0.05 * std::sqrt(2.0)}, {3, 4, 0, 0.25}, {32000, 32000, 32000, 1600.0 * std::sqrt(3.0)}}) {
    const auto r = model.step({x, y, z}, {}, sat);
    EXPECT_NEAR(std::ldexp(static_cast<double>(r.outputs[0]), -n), want, std::ldexp(1.0, -n)) << x << " " << y << " " << z;
  }
  EXPECT_EQ(sat.back(), 0);
}

namespace {

std::string emit_small_step_program(const SmallStep& step, const FixedFormats& formats) {
  FunctionInterface io;
  io.input_expressions = {{"cx", "static_cast<int32_t>(in.cx)"}, {"cy", "static_cast<int32_t>(in.cy)"},
                          {"ok", "static_cast<int32_t>(in.ok ? 1 : 0)"}};
  io.state_lvalues = {{"s", "st.s"}};
  io.output_lvalues = {{"norm", "out[0]"}, {"ux", "out[1]"}, {"gated", "out[2]"}};
  io.saturation_counters = "st.saturations";
  io.unexpected_overflows = "st.unexpected";
  std::ostringstream p;
  p << "#include <stdio.h>\n#include \"mpo_step_ops.hpp\"\n"
    << "struct In { int16_t cx; int16_t cy; bool ok; };\n"
    << "struct St { int32_t s; uint16_t saturations[" << std::max(1, formats.saturation_counters)
    << "]; uint16_t unexpected; };\n"
    << "static void step(St& st, const In& in, int32_t* out) {\n"
    << emit_function_body(step.g, formats, io) << "}\n"
    << "int main() {\n  St st = St();\n  long cx, cy;\n  while (scanf(\"%ld %ld\", &cx, &cy) == 2) {\n"
    << "    In in; in.cx = static_cast<int16_t>(cx); in.cy = static_cast<int16_t>(cy); in.ok = true;\n"
    << "    int32_t out[3];\n    step(st, in, out);\n"
    << "    printf(\"%ld %ld %ld %ld %u\\n\", static_cast<long>(out[0]), static_cast<long>(out[1]),"
    << " static_cast<long>(out[2]), static_cast<long>(st.s), static_cast<unsigned>(st.unexpected));\n  }\n  return 0;\n}\n";
  return p.str();
}

}  // namespace

TEST(Emitter, CompiledCodeEqualsTheBitTrueModelWordForWord) {
  SmallStep step;
  const FixedFormats formats = choose_formats(step.g, analyse_ranges(step.g), FixedPointOptions{});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mpo_emit_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "step.cpp") << emit_small_step_program(step, formats);
  const std::string compile = std::string(MPO_HOST_CXX) +
                              " -std=c++03 -pedantic -Wno-long-long -Wall -Wextra -Wconversion -Werror -O2 -I" +
                              MPO_RUNTIME_DIR + " " + (dir / "step.cpp").string() + " -o " + (dir / "step").string() +
                              " 2> " + (dir / "compile.log").string();
  ASSERT_EQ(std::system(compile.c_str()), 0) << std::ifstream(dir / "compile.log").rdbuf();

  BitTrueModel model(step.g, formats);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> count(-6000, 6000);
  std::ostringstream input, expected;
  std::vector<uint16_t> sat(model.counter_count(), 0);
  std::vector<int32_t> state{0};
  for (int k = 0; k < 3000; ++k) {
    const int cx = k == 0 ? 0 : count(rng), cy = k == 0 ? 0 : count(rng);  // k = 0: the clamped divisor
    input << cx << " " << cy << "\n";
    const auto r = model.step({cx, cy, 1}, state, sat);
    state = r.next_states;
    expected << r.outputs[0] << " " << r.outputs[1] << " " << r.outputs[2] << " " << state[0] << " " << sat.back() << "\n";
  }
  std::ofstream(dir / "in.txt") << input.str();
  ASSERT_EQ(std::system(((dir / "step").string() + " < " + (dir / "in.txt").string() + " > " + (dir / "out.txt").string()).c_str()), 0);
  std::stringstream actual;
  actual << std::ifstream(dir / "out.txt").rdbuf();
  EXPECT_EQ(actual.str(), expected.str());
  std::filesystem::remove_all(dir);
}
