// mpo cost's estimator and cycle table (issues 3, 19): the low/high estimate of a small hand-built graph
// equals its sum worked out by hand from a test table, and bad tables stop with the file,
// the line and the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "codegen/cost/cycle_table.hpp"
#include "codegen/cost/step_cost.hpp"
#include "model/config/config.hpp"

namespace {

using namespace mpo;

// Every operation with its test cycles (low; high is low + kHighOffset): distinct numbers, so
// a miscount shows.
const std::vector<std::pair<std::string, long>> kTestCycles = {
    {"input", 2},  {"state", 3},  {"constant", 5}, {"add", 7},   {"sub", 11},   {"mul", 13}, {"neg", 17},
    {"div", 19},   {"sqrt", 23},  {"atan2", 29},   {"asin", 31}, {"sin", 37},   {"cos", 41}, {"clamp", 43},
    {"less", 47},  {"select", 53}, {"and", 59},    {"or", 61},   {"not", 67},   {"dot", 71}, {"norm", 79}};
const long kHighOffset = 1000;
const long kTestPerTermLow = 73, kTestPerTermHigh = 97;

struct TempTable {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mpo_cost_test_" + std::to_string(::getpid()));
  TempTable() { std::filesystem::create_directories(dir); }
  ~TempTable() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& text) const {
    const std::string path = (dir / "table.toml").string();
    std::ofstream(path) << text;
    return path;
  }
};

std::string entry(const std::string& key, long low) {
  std::ostringstream s;
  s << "[" << key << "]\nlow = " << low << "\nhigh = " << low + kHighOffset
    << "\ntag = \"E\"\nsource = \"test\"\nnote = \"test\"\n\n";
  return s.str();
}

std::string good_table() {
  std::string t;
  for (const auto& [name, cycles] : kTestCycles) t += entry("op." + name, cycles);
  for (const std::string sum : {"[op.dot]\nlow = 71\n", "[op.norm]\nlow = 79\n"})
    t.replace(t.find(sum), sum.size(),
              sum + "per_term_low = " + std::to_string(kTestPerTermLow) + "\nper_term_high = " + std::to_string(kTestPerTermHigh) +
                  "\n");
  t += entry("overhead.call", 100) + entry("overhead.interrupt", 200) + entry("overhead.per_root", 4) +
       entry("overhead.per_saturation_counter", 9);
  return t;
}

// The message of the ConfigError load_cycle_table throws, or "" if it does not throw.
std::string load_error(const std::string& path) {
  try {
    cost::load_cycle_table(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// `text` with its first `old` replaced by `now`.
std::string replaced(std::string text, const std::string& old, const std::string& now) {
  return text.replace(text.find(old), old.size(), now);
}

// The line (1-based) of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(CostTable, EstimateOfAHandBuiltGraphEqualsTheHandSum) {
  TempTable tmp;
  const cost::CycleTable table = cost::load_cycle_table(tmp.write(good_table()));
  ir::Graph g;
  const int x = g.input("x", ir::Interval{-1, 1});
  const int y = g.input("y", ir::Interval{1, 2});
  const int s = g.state("s", ir::Interval{-1, 1});
  const int p = g.mul(x, g.constant(0.5));
  const int q = g.div(g.add(p, s), y);
  const int dead = g.sin(x);  // no root reaches it: not counted
  (void)dead;
  g.output("q", q);
  g.state_update("s", g.clamp(q, ir::Interval{-1, 1}));
  const cost::StepCost c = cost::estimate_step_cost(g, table, 3);
  // Live: 2 inputs, 1 state, 1 constant, mul, add, div, clamp: 8 nodes. By hand from kTestCycles:
  const long ops_low = 2 * 2 + 3 + 5 + 13 + 7 + 19 + 43;
  EXPECT_EQ(c.op_cycles.low, ops_low);
  EXPECT_EQ(c.op_cycles.high, ops_low + 8 * kHighOffset);
  EXPECT_EQ(c.operations, 4);
  EXPECT_EQ(c.by_op.count(ir::Op::sin), 0u);
  EXPECT_EQ(c.by_op.at(ir::Op::input).count, 2);
  EXPECT_EQ(c.by_op.at(ir::Op::input).cycles.high, 2 * (2 + kHighOffset));
  // Overhead: call 100 + interrupt 200 + 2 roots x 4 + 3 counters x 9, and high: each + 1000.
  EXPECT_EQ(c.overhead_cycles.low, 100 + 200 + 2 * 4 + 3 * 9);
  EXPECT_EQ(c.overhead_cycles.high, 1100 + 1200 + 2 * 1004 + 3 * 1009);
  EXPECT_EQ(c.total_range().low, ops_low + 335);
  EXPECT_EQ(c.total_cycles(), c.total_range().high);  // the budget figure is the high bound
}

// A dot costs its fixed part plus one per_term per product: 3 terms, 71 + 3 x 73 low and
// 1071 + 3 x 97 high.
TEST(CostTable, DotCostsItsTerms) {
  TempTable tmp;
  const cost::CycleTable table = cost::load_cycle_table(tmp.write(good_table()));
  ir::Graph g;
  const int a = g.input("a", ir::Interval{-1, 1}), b = g.input("b", ir::Interval{-1, 1}), c = g.input("c", ir::Interval{-1, 1});
  g.output("d", g.dot({ir::DotTerm{a, b, false}, ir::DotTerm{b, c, true}, ir::DotTerm{a, c, false}}));
  const cost::StepCost cost = cost::estimate_step_cost(g, table, 1);
  EXPECT_EQ(cost.by_op.at(ir::Op::dot).cycles.low, 71 + 3 * kTestPerTermLow);
  EXPECT_EQ(cost.by_op.at(ir::Op::dot).cycles.high, 1071 + 3 * kTestPerTermHigh);
  EXPECT_EQ(cost.op_cycles.low, 3 * 2 + 71 + 3 * kTestPerTermLow);
}

// A saturating dot (one with bounds: dot_finish_clamped) pays the entry's clamp on top,
// an unbounded one does not: 71 + 2 x 73 + 5 low and 1071 + 2 x 97 + 500 high, from the
// numbers written here.
TEST(CostTable, ASaturatingDotPaysItsClamp) {
  TempTable tmp;
  const std::string dot = "[op.dot]\nlow = 71\n";
  const cost::CycleTable table =
      cost::load_cycle_table(tmp.write(replaced(good_table(), dot, dot + "clamp_low = 5\nclamp_high = 500\n")));
  ir::Graph g;
  const int a = g.input("a", ir::Interval{-1, 1}), b = g.input("b", ir::Interval{-1, 1});
  g.output("d", g.dot({ir::DotTerm{a, b, false}, ir::DotTerm{b, b, false}}, ir::Interval{-0.5, 0.5}));
  g.output("e", g.dot({ir::DotTerm{a, a, false}, ir::DotTerm{a, b, true}}));
  const cost::StepCost cost = cost::estimate_step_cost(g, table, 1);
  EXPECT_EQ(cost.by_op.at(ir::Op::dot).count, 2);
  EXPECT_EQ(cost.by_op.at(ir::Op::dot).cycles.low, (71 + 2 * kTestPerTermLow + 5) + (71 + 2 * kTestPerTermLow));
  EXPECT_EQ(cost.by_op.at(ir::Op::dot).cycles.high, (1071 + 2 * kTestPerTermHigh + 500) + (1071 + 2 * kTestPerTermHigh));
}

// The root of a dot is one norm, costed the same way: 79 + 3 x 73 low, 1079 + 3 x 97 high.
TEST(CostTable, NormCostsItsTerms) {
  TempTable tmp;
  const cost::CycleTable table = cost::load_cycle_table(tmp.write(good_table()));
  ir::Graph g;
  const int a = g.input("a", ir::Interval{-1, 1}), b = g.input("b", ir::Interval{-1, 1}), c = g.input("c", ir::Interval{-1, 1});
  g.output("n", g.sqrt(g.dot({ir::DotTerm{a, a, false}, ir::DotTerm{b, b, false}, ir::DotTerm{c, c, false}})));
  const cost::StepCost cost = cost::estimate_step_cost(g, table, 1);
  EXPECT_EQ(cost.by_op.at(ir::Op::norm).cycles.low, 79 + 3 * kTestPerTermLow);
  EXPECT_EQ(cost.by_op.at(ir::Op::norm).cycles.high, 1079 + 3 * kTestPerTermHigh);
}

// A known answer from the committed table's own numbers, worked by hand from
// c28x_cycles.toml (not from the code): y = clamp(a * b + c, [-1, 1]) with a 2-term norm
// beside it. Live: 3 inputs (2 / 5 each), mul 19 / 43, add 21 / 48, clamp 15 / 33, norm
// 235 + 2 x 8 / 761 + 2 x 25; 2 roots (2 / 5 each), 1 counter (2 / 3), call 16 / 38,
// interrupt 37 / 68.
TEST(CostTable, CommittedTableKnownAnswer) {
  const cost::CycleTable table = cost::load_cycle_table(MPO_RUNTIME_DIR "/../cost/c28x_cycles.toml");
  ir::Graph g;
  const int a = g.input("a", ir::Interval{-1, 1}), b = g.input("b", ir::Interval{-1, 1}), c = g.input("c", ir::Interval{-1, 1});
  g.output("y", g.clamp(g.add(g.mul(a, b), c), ir::Interval{-1, 1}));
  g.output("n", g.sqrt(g.dot({ir::DotTerm{a, a, false}, ir::DotTerm{b, b, false}})));
  const cost::StepCost cost = cost::estimate_step_cost(g, table, 1);
  EXPECT_EQ(cost.op_cycles.low, 3 * 2 + 19 + 21 + 15 + 235 + 2 * 8);
  EXPECT_EQ(cost.op_cycles.high, 3 * 5 + 43 + 48 + 33 + 761 + 2 * 25);
  EXPECT_EQ(cost.overhead_cycles.low, 16 + 37 + 2 * 2 + 2);
  EXPECT_EQ(cost.overhead_cycles.high, 38 + 68 + 2 * 5 + 3);
}

TEST(CostTable, CommittedTableHasEveryOperationWithLowAtMostHigh) {
  const cost::CycleTable table = cost::load_cycle_table(MPO_RUNTIME_DIR "/../cost/c28x_cycles.toml");
  for (const ir::Op op : cost::all_ops()) {
    ASSERT_EQ(table.ops.count(op), 1u) << ir::to_string(op);
    const cost::CycleEntry& e = table.ops.at(op);
    EXPECT_LE(e.cycles.low, e.cycles.high) << ir::to_string(op);
    EXPECT_LE(e.per_term.low, e.per_term.high) << ir::to_string(op);
    EXPECT_FALSE(e.source.empty()) << ir::to_string(op);
    // An estimate is a range: only a verified entry may claim one number.
    if (e.tag == "E") {
      EXPECT_LT(e.cycles.low, e.cycles.high) << ir::to_string(op);
    }
  }
  EXPECT_EQ(table.ops.size(), kTestCycles.size());
  for (const auto& [name, e] : table.overhead) EXPECT_LE(e.cycles.low, e.cycles.high) << name;
}

// Loading `text` fails with "<file>:<line of line_needle>: key '<key>': ...<what>...".
void expect_error_at(const std::string& text, const std::string& line_needle, const std::string& key,
                     const std::string& what) {
  TempTable tmp;
  const std::string path = tmp.write(text);
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path + ":" + std::to_string(line_of(text, line_needle)) + ": key '" + key + "'"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
}

TEST(CostTable, UnmodifiedTestTableLoads) {
  TempTable tmp;
  EXPECT_EQ(load_error(tmp.write(good_table())), "");
}

TEST(CostTable, UnknownOperationNamesFileLineAndKey) {
  expect_error_at(good_table() + entry("op.frobnicate", 1), "[op.frobnicate]", "op.frobnicate", "unknown operation");
}

TEST(CostTable, UnknownKeyNamesFileLineAndKey) {  // the old single `cycles` is no longer a key
  expect_error_at(replaced(good_table(), "[op.mul]\nlow = 13\n", "[op.mul]\nlow = 13\ncycles = 13\n"), "cycles = 13",
                  "op.mul.cycles", "unknown key");
}

TEST(CostTable, MissingHighNamesFileLineAndKey) {
  expect_error_at(replaced(good_table(), "[op.mul]\nlow = 13\nhigh = 1013\n", "[op.mul]\nlow = 13\n"), "[op.mul]",
                  "op.mul.high", "missing");
}

TEST(CostTable, LowAboveHighNamesFileLineAndKey) {
  expect_error_at(replaced(good_table(), "[op.mul]\nlow = 13\n", "[op.mul]\nlow = 1014\n"), "low = 1014", "op.mul.low",
                  "must not exceed high");
}

TEST(CostTable, NegativeCyclesNameFileLineAndKey) {
  expect_error_at(replaced(good_table(), "[op.mul]\nlow = 13", "[op.mul]\nlow = -13"), "low = -13", "op.mul.low",
                  "non-negative");
}

TEST(CostTable, NonIntegerCyclesNameFileLineAndKey) {
  expect_error_at(replaced(good_table(), "high = 1013", "high = 1013.5"), "high = 1013.5", "op.mul.high",
                  "non-negative integer");
  expect_error_at(replaced(good_table(), "high = 1013", "high = \"1013\""), "high = \"1013\"", "op.mul.high",
                  "non-negative integer");
}

TEST(CostTable, PerTermLowWithoutHighNamesFileLineAndKey) {
  const std::string text = replaced(good_table(), "per_term_high = " + std::to_string(kTestPerTermHigh) + "\n", "");
  expect_error_at(text, "[op.dot]", "op.dot.per_term_high", "missing");
}

TEST(CostTable, BadTagNamesFileLineAndKey) {
  expect_error_at(replaced(good_table(), "[op.neg]\nlow = 17\nhigh = 1017\ntag = \"E\"",
                           "[op.neg]\nlow = 17\nhigh = 1017\ntag = \"maybe\""),
                  "tag = \"maybe\"", "op.neg.tag", "must be");
}

TEST(CostTable, MissingSourceNamesFileLineAndKey) {
  const std::string text = replaced(good_table(), "tag = \"E\"\nsource = \"test\"\nnote = \"test\"\n\n[op.sub]",
                                    "tag = \"E\"\nnote = \"test\"\n\n[op.sub]");  // [op.add] without its source
  expect_error_at(text, "[op.add]", "op.add.source", "missing");
}

TEST(CostTable, MissingOperationNamesTheKey) {
  TempTable tmp;
  EXPECT_NE(load_error(tmp.write(replaced(good_table(), entry("op.sub", 11), ""))).find("key 'op.sub'"), std::string::npos);
}

TEST(CostTable, HalfAClampPairIsRejected) {
  const std::string dot = "[op.dot]\nlow = 71\n";
  expect_error_at(replaced(good_table(), dot, dot + "clamp_low = 5\n"), "[op.dot]", "op.dot.clamp_high", "missing");
}

}  // namespace
