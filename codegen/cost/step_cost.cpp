#include "codegen/cost/step_cost.hpp"

namespace mpo::cost {

StepCost estimate_step_cost(const ir::Graph& graph, const CycleTable& table, int saturation_counters) {
  StepCost c;
  for (const int id : graph.live_nodes()) {
    const ir::Op op = graph.node(id).op;
    const CycleEntry& cost = table.ops.at(op);
    const long terms = static_cast<long>(graph.node(id).args.size() / 2);  // a dot's products
    const long cycles = cost.cycles + (op == ir::Op::dot || op == ir::Op::norm ? terms * cost.per_term : 0);
    OpCost& entry = c.by_op[op];
    ++entry.count;
    entry.cycles += cycles;
    c.op_cycles += cycles;
    if (op != ir::Op::input && op != ir::Op::state && op != ir::Op::constant) ++c.operations;
  }
  const long roots = static_cast<long>(graph.outputs().size() + graph.state_updates().size());
  // The generated step keeps at least one counter (an array cannot be empty).
  const long counters = saturation_counters > 1 ? saturation_counters : 1;
  c.overhead_cycles = table.overhead.at("call").cycles + table.overhead.at("interrupt").cycles +
                      roots * table.overhead.at("per_root").cycles +
                      counters * table.overhead.at("per_saturation_counter").cycles;
  return c;
}

}  // namespace mpo::cost
