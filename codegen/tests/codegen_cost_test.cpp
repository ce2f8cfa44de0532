// mpo cost's estimator and cycle table (issue 3): the estimate of a small hand-built graph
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

// Every operation with its test cycles: distinct numbers, so a miscount shows.
const std::vector<std::pair<std::string, long>> kTestCycles = {
    {"input", 2},  {"state", 3},  {"constant", 5}, {"add", 7},   {"sub", 11},   {"mul", 13}, {"neg", 17},
    {"div", 19},   {"sqrt", 23},  {"atan2", 29},   {"asin", 31}, {"sin", 37},   {"cos", 41}, {"clamp", 43},
    {"less", 47},  {"select", 53}, {"and", 59},    {"or", 61},   {"not", 67},   {"dot", 71}, {"norm", 79}};
const long kTestDotPerTerm = 73;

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

std::string entry(const std::string& key, long cycles) {
  std::ostringstream s;
  s << "[" << key << "]\ncycles = " << cycles << "\ntag = \"E\"\nsource = \"test\"\nnote = \"test\"\n\n";
  return s.str();
}

std::string good_table() {
  std::string t;
  for (const auto& [name, cycles] : kTestCycles) t += entry("op." + name, cycles);
  for (const std::string sum : {"[op.dot]\ncycles = 71\n", "[op.norm]\ncycles = 79\n"})
    t.replace(t.find(sum), sum.size(), sum + "per_term = " + std::to_string(kTestDotPerTerm) + "\n");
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
  // Live: 2 inputs, 1 state, 1 constant, mul, add, div, clamp. By hand from kTestCycles:
  const long ops = 2 * 2 + 3 + 5 + 13 + 7 + 19 + 43;
  EXPECT_EQ(c.op_cycles, ops);
  EXPECT_EQ(c.operations, 4);
  EXPECT_EQ(c.by_op.count(ir::Op::sin), 0u);
  EXPECT_EQ(c.by_op.at(ir::Op::input).count, 2);
  // Overhead: call 100 + interrupt 200 + 2 roots x 4 + 3 counters x 9.
  EXPECT_EQ(c.overhead_cycles, 100 + 200 + 2 * 4 + 3 * 9);
  EXPECT_EQ(c.total_cycles(), ops + 335);
}

// A dot costs its fixed part plus one per_term per product: 3 terms, 71 + 3 x 73.
TEST(CostTable, DotCostsItsTerms) {
  TempTable tmp;
  const cost::CycleTable table = cost::load_cycle_table(tmp.write(good_table()));
  ir::Graph g;
  const int a = g.input("a", ir::Interval{-1, 1}), b = g.input("b", ir::Interval{-1, 1}), c = g.input("c", ir::Interval{-1, 1});
  g.output("d", g.dot({ir::DotTerm{a, b, false}, ir::DotTerm{b, c, true}, ir::DotTerm{a, c, false}}));
  const cost::StepCost cost = cost::estimate_step_cost(g, table, 1);
  EXPECT_EQ(cost.by_op.at(ir::Op::dot).cycles, 71 + 3 * kTestDotPerTerm);
  EXPECT_EQ(cost.op_cycles, 3 * 2 + 71 + 3 * kTestDotPerTerm);
}

// The root of a dot is one norm, costed the same way: 79 + 3 x 73.
TEST(CostTable, NormCostsItsTerms) {
  TempTable tmp;
  const cost::CycleTable table = cost::load_cycle_table(tmp.write(good_table()));
  ir::Graph g;
  const int a = g.input("a", ir::Interval{-1, 1}), b = g.input("b", ir::Interval{-1, 1}), c = g.input("c", ir::Interval{-1, 1});
  g.output("n", g.sqrt(g.dot({ir::DotTerm{a, a, false}, ir::DotTerm{b, b, false}, ir::DotTerm{c, c, false}})));
  const cost::StepCost cost = cost::estimate_step_cost(g, table, 1);
  EXPECT_EQ(cost.by_op.at(ir::Op::norm).cycles, 79 + 3 * kTestDotPerTerm);
  EXPECT_EQ(cost.op_cycles, 3 * 2 + 79 + 3 * kTestDotPerTerm);
}

TEST(CostTable, CommittedTableLoadsWithEveryOperation) {
  const cost::CycleTable table = cost::load_cycle_table(MPO_RUNTIME_DIR "/../cost/c28x_cycles.toml");
  EXPECT_EQ(table.ops.size(), kTestCycles.size());
  for (const auto& [op, e] : table.ops) EXPECT_FALSE(e.source.empty()) << ir::to_string(op);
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

TEST(CostTable, UnknownOperationNamesFileLineAndKey) {
  expect_error_at(good_table() + entry("op.frobnicate", 1), "[op.frobnicate]", "op.frobnicate", "unknown operation");
}

TEST(CostTable, NegativeCyclesNameFileLineAndKey) {
  expect_error_at(replaced(good_table(), "[op.mul]\ncycles = 13", "[op.mul]\ncycles = -13"), "cycles = -13",
                  "op.mul.cycles", "non-negative");
}

TEST(CostTable, MissingSourceNamesFileLineAndKey) {
  const std::string text = replaced(good_table(), "tag = \"E\"\nsource = \"test\"\nnote = \"test\"\n\n[op.sub]",
                                    "tag = \"E\"\nnote = \"test\"\n\n[op.sub]");  // [op.add] without its source
  expect_error_at(text, "[op.add]", "op.add.source", "missing");
}

TEST(CostTable, MissingOperationAndBadTagAreErrors) {
  TempTable tmp;
  EXPECT_NE(load_error(tmp.write(replaced(good_table(), entry("op.sub", 11), ""))).find("key 'op.sub'"), std::string::npos);
  const std::string bad_tag = replaced(good_table(), "[op.neg]\ncycles = 17\ntag = \"E\"", "[op.neg]\ncycles = 17\ntag = \"maybe\"");
  EXPECT_NE(load_error(tmp.write(bad_tag)).find("key 'op.neg.tag'"), std::string::npos);
  EXPECT_EQ(load_error(tmp.write(good_table())), "");  // the unmodified table loads
}

}  // namespace
