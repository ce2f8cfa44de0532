#include "codegen/generate/generator.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "codegen/config/config_hash.hpp"
#include "codegen/config/generator_config.hpp"
#include "codegen/emit/function_emitter.hpp"
#include "codegen/mathfn/math_data.hpp"
#include "codegen/mathfn/quantize.hpp"
#include "codegen/qformat/formats.hpp"
#include "codegen/profile/profile_file.hpp"
#include "codegen/qformat/step_formats.hpp"
#include "codegen/ranges/range_analysis.hpp"
#include "codegen/stack/step_stack_table.hpp"
#include "codegen/step/step_graph.hpp"
#include "codegen/symbolic/to_graph.hpp"
#include "model/io/atomic_file.hpp"

namespace mpo::codegen {

namespace {

const char* const kRuntimeHeaders[] = {"mpo_c28x.hpp", "mpo_fixed.hpp", "mpo_math.hpp", "mpo_step_ops.hpp"};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct OpCounts {
  std::map<std::string, int> by_op;
  int total = 0;
};

OpCounts count_ops(const ir::Graph& g) {
  OpCounts c;
  for (const int id : g.live_nodes()) {
    const ir::Op op = g.node(id).op;
    if (op == ir::Op::input || op == ir::Op::state || op == ir::Op::constant) continue;
    ++c.by_op[ir::to_string(op)];
    ++c.total;
  }
  return c;
}

std::string c_name(const std::string& state) {
  std::string s = state;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

// The inputs of both functions: the Inputs struct's fields, widened to int32_t.
ir::FunctionInterface input_interface() {
  ir::FunctionInterface io;
  const char* axes[] = {"_x", "_y", "_z"};
  for (int i = 0; i < 3; ++i) {
    for (const char* triad : {"gyro", "accel", "mag"})
      io.input_expressions[std::string(triad) + axes[i]] =
          "static_cast<int32_t>(in->" + std::string(triad) + "[" + std::to_string(i) + "])";
  }
  for (const char* flag : {"gyro_valid", "accel_valid", "mag_valid"})
    io.input_expressions[flag] = std::string("static_cast<int32_t>(in->") + flag + " ? 1 : 0)";
  io.input_expressions["gps_valid"] = "static_cast<int32_t>(in->gps.valid ? 1 : 0)";
  io.input_expressions["gps_speed_centiknots"] = "in->gps.speed_centiknots";
  io.input_expressions["gps_course_centideg"] = "in->gps.course_centideg";
  io.input_expressions["gps_age_samples"] = "static_cast<int32_t>(in->gps.age_samples)";
  return io;
}

size_t status_flag_count() { return sizeof(ir::kStatusFlags) / sizeof(ir::kStatusFlags[0]); }

ir::FunctionInterface step_interface(const ir::StepGraph& step) {
  ir::FunctionInterface io = input_interface();
  for (const std::string& name : step.state_names) io.state_lvalues[name] = "s->" + c_name(name);
  for (size_t i = 0; i < step.attitude_states.size(); ++i)
    io.output_lvalues[step.attitude_states[i]] = "out->attitude[" + std::to_string(i) + "]";
  for (size_t k = 0; k < status_flag_count(); ++k) io.output_lvalues[ir::kStatusFlags[k]] = "flags[" + std::to_string(k) + "]";
  return io;
}

// init writes every state word, converted to the state's format.
ir::FunctionInterface init_interface(const ir::StepGraph& step, const ir::StepFormats& formats) {
  ir::FunctionInterface io = input_interface();
  for (const std::string& name : step.state_names) io.output_lvalues[name] = "s->" + c_name(name);
  io.output_formats = formats.state_n;
  io.saturation_counters = "init_saturations";
  return io;
}

std::string table_literal(const char* name, const mathfn::QuantizedPolynomial& p) {
  std::ostringstream s;
  s << "static const int32_t " << name << "_coeff[" << p.coeff.size() << "] = {";
  for (size_t k = 0; k < p.coeff.size(); ++k) s << (k ? ", " : "") << "static_cast<int32_t>(" << p.coeff[k] << "L)";
  s << "};\nstatic const int16_t " << name << "_q[" << p.q.size() << "] = {";
  for (size_t k = 0; k < p.q.size(); ++k) s << (k ? ", " : "") << p.q[k];
  s << "};\n";
  return s.str();
}

// The polynomial `name` unrolled: mpo_math::horner's loop with every shift a literal, the
// same horner_step calls in the same order (so the same words as the bit-true model's loop).
std::string unrolled_polynomial(const char* name, const mathfn::QuantizedPolynomial& p) {
  std::ostringstream s;
  const size_t n = p.coeff.size();
  s << "/* " << name << "'s polynomial in z (IQ" << p.z_q << "), Horner's rule unrolled (mpo_math::horner). */\n"
    << "int32_t " << name << "_polynomial(int32_t z, uint16_t* counter) {\n";
  if (n == 1) s << "  (void)z;\n  (void)counter;\n";
  s << "  int32_t h = " << name << "_coeff[" << n - 1 << "];\n";
  for (size_t k = n - 1; k-- > 0;)
    s << "  h = mpo_math::horner_step(h, z, " << p.q[k + 1] + p.z_q - p.q[k] << ", " << name << "_coeff[" << k
      << "], counter);\n";
  s << "  return h;\n}\n\n";
  return s.str();
}

struct Emission {
  profile::ProfileFile profile;
  std::string profile_name;  // "" when no profile is used
  ir::StepGraph step;
  ir::StepFormats step_formats;
  ir::FixedFormats formats;  // the step's (step_formats.step)
  std::string hash;
};

// A positive quantity in millionths of a unit, as an exact integer for the firmware's
// compile-time comparison (target/loop/board_check.hpp).
unsigned long millionths(double value) { return static_cast<unsigned long>(std::llround(value * 1e6)); }

// Issue 18: the rate and sensor this configuration was generated for, so a firmware built
// against another loop rate or sensor scale does not compile. LSBs in the units of
// [sensor] (SCHEMA.md), the data sheet's, in millionths; ranges in counts.
std::string board_constants(const EstimatorConfig& c) {
  std::ostringstream h;
  h << "/* The rate and sensor this configuration was generated for: a firmware checks them at\n"
    << " * compile time against its loop and sensor driver (target/loop/board_check.hpp). LSBs in\n"
    << " * millionths of deg/s, mg and mgauss; full scale in counts. */\n"
    << "static const uint32_t sample_rate_millihz = " << millionths(c.sample_rate_hz / 1000.0) << "UL;\n"
    << "static const uint32_t gyro_lsb_micro_dps = " << millionths(c.sensor.gyro.lsb * kRadToDeg) << "UL;\n"
    << "static const uint32_t accel_lsb_micro_mg = " << millionths(c.sensor.accel.lsb / kMs2PerMg) << "UL;\n"
    << "static const uint32_t mag_lsb_micro_mgauss = " << millionths(c.sensor.mag.lsb / kUtPerMgauss) << "UL;\n"
    << "static const int32_t gyro_full_scale_counts = " << c.sensor.gyro.max_count << ";\n"
    << "static const int32_t accel_full_scale_counts = " << c.sensor.accel.max_count << ";\n"
    << "static const int32_t mag_full_scale_counts = " << c.sensor.mag.max_count << ";\n\n";
  return h.str();
}

// The step's measured stack (issue 19): what a firmware sizes its stack from
// (verification/cross/scripts/firmware_stack.sh), and the ctest cross_step_stack_is_current
// checks against this very code.
std::string step_stack_constant(const EstimatorConfig& c, const GeneratorInputs& inputs) {
  uint32_t bytes = 0;
  if (!inputs.step_stack_table.empty()) {
    const stack::StepStackTable table = stack::read_step_stack_table(inputs.step_stack_table);
    const auto row = table.find(c.name);
    if (row != table.end()) bytes = row->second;
  }
  std::ostringstream h;
  h << "/* The step's stack need in bytes on the Cortex-M3 proxy (arm-none-eabi-g++ -O2): its frame\n"
    << " * plus its deepest chain of callees' frames (-fstack-usage, -fcallgraph-info), measured by\n"
    << " * verification/cross/scripts/step_stack.sh into codegen/stack/step_stack_cortex_m3.csv.\n"
    << " * 0: not measured (a configuration outside that table). */\n"
    << "static const uint32_t step_stack_bytes_cortex_m3 = " << bytes << "UL;\n\n";
  return h.str();
}

std::string header_text(const EstimatorConfig& config, const Emission& e, const GeneratorInputs& inputs) {
  const ir::Graph& g = e.step.graph;
  const OpCounts ops = count_ops(g);
  std::ostringstream h;
  h << "/* Generated by mpo generate: do not edit. Regenerate with `mpo generate --all`.\n"
    << " *\n"
    << " * configuration:        " << config.name << " (" << to_string(config.kind) << ", " << to_string(config.form)
    << ", " << std::setprecision(17) << config.sample_rate_hz << " Hz)\n"
    << " * configuration hash:   " << e.hash << " (FNV-1a 64 of its canonical text)\n"
    << " * generator hash:       " << inputs.sources_hash << " (codegen sources and codegen/VERSION)\n"
    << " * GiNaC:                " << symbolic::ginac_version() << "\n"
    << " * operations per step:  " << ops.total << " (";
  bool first = true;
  for (const auto& [op, count] : ops.by_op) {
    h << (first ? "" : ", ") << op << " " << count;
    first = false;
  }
  h << ")\n * Q formats:            " << config.name << "/qformats.csv\n"
    << " * profiled bounds:      "
    << (e.profile_name.empty() ? std::string("none (every interval is bounded)")
                               : "codegen/profiles/" + e.profile_name + " (" +
                                     std::to_string(e.profile.step.size() + e.profile.init.size()) + " signals)")
    << "\n * overflow policy:      " << to_string(config.fixed_point.overflow)
    << (config.fixed_point.overflow == OverflowPolicy::trap ? " (build with MPO_FIXED_TRAP and define mpo_fixed_trap())"
                                                             : " (saturate and count)")
    << "\n */\n";
  const std::string guard = "MPO_GENERATED_" + config.name + "_HPP";
  h << "#ifndef " << guard << "\n#define " << guard << "\n\n";
  // A configuration stated as "trap" (a host run proving that no overflow happens) must not
  // end up in a saturating build by accident.
  if (config.fixed_point.overflow == OverflowPolicy::trap)
    h << "#ifndef MPO_FIXED_TRAP\n#error \"" << config.name
      << ": overflow = \\\"trap\\\": build with -DMPO_FIXED_TRAP and define mpo_fixed_trap()\"\n#endif\n\n";
  h << "#include \"../common/mpo_step_ops.hpp\"\n\nnamespace "
    << config.name << " {\n\n";
  h << "/* The step's integer inputs (DESIGN.md 5.2 item 1). */\nstruct GpsFix {\n  bool valid;\n  bool is_new;\n"
    << "  int32_t speed_centiknots; /* 0.01 kn */\n  int32_t course_centideg; /* 0.01 deg true, [0, 36000) */\n"
    << "  uint16_t age_samples; /* since it arrived; 0xFFFF = never */\n};\n\n"
    << "struct Inputs {\n  int16_t gyro[3];  /* sign-extended counts */\n  int16_t accel[3];\n  int16_t mag[3];\n"
    << "  bool gyro_valid;\n  bool accel_valid;\n  bool mag_valid;\n  GpsFix gps;\n};\n\n";
  h << "struct State {\n";
  for (const ir::Node& n : g.nodes())
    if (n.op == ir::Op::state) {
      int id = 0;
      for (size_t k = 0; k < g.nodes().size(); ++k)
        if (&g.nodes()[k] == &n) id = static_cast<int>(k);
      h << "  int32_t " << c_name(n.name) << ";  /* IQ" << e.formats.nodes[static_cast<size_t>(id)].n << " */\n";
    }
  h << "  uint16_t saturations[" << std::max(1, e.formats.saturation_counters) << "];  /* per saturating signal, qformats.csv */\n"
    << "  uint16_t unexpected_overflows;\n};\n\n";
  h << "struct Outputs {\n  int32_t attitude[" << e.step.attitude_states.size() << "];  /* ";
  for (size_t i = 0; i < e.step.attitude_states.size(); ++i) {
    int id = -1;
    for (const auto& out : g.outputs())
      if (out.first == e.step.attitude_states[i]) id = out.second;
    h << (i ? ", " : "") << e.step.attitude_states[i] << " IQ" << e.formats.nodes[static_cast<size_t>(id)].n;
  }
  h << " */\n  uint16_t status;  /* bit k: ";
  for (size_t k = 0; k < status_flag_count(); ++k) h << (k ? ", " : "") << k << " " << (ir::kStatusFlags[k] + 7);
  h << ", " << status_flag_count() << " any saturation or overflow since init */\n"
    << "  uint16_t saturations;  /* sum of the state's counters, saturating at 0xFFFF */\n};\n\n";
  h << "/* Fractional bits of the attitude words. */\nstatic const int attitude_q[" << e.step.attitude_states.size() << "] = {";
  for (size_t i = 0; i < e.step.attitude_states.size(); ++i) {
    int id = -1;
    for (const auto& out : g.outputs())
      if (out.first == e.step.attitude_states[i]) id = out.second;
    h << (i ? ", " : "") << e.formats.nodes[static_cast<size_t>(id)].n;
  }
  h << "};\n\n" << board_constants(config) << step_stack_constant(config, inputs);
  h << "/* Alignment at rest from one sample (eq. 65-67): sets every state word and clears the\n"
    << " * counters. Level when the accelerometer is invalid, heading 0 when the magnetometer is. */\n"
    << "void init(State* s, const Inputs* in);\n"
    << "/* Every state word, in the generator's order (the bit-true model's state order). */\n"
    << "static const int state_count = " << [&] {
         int k = 0;
         for (const ir::Node& n : g.nodes()) k += n.op == ir::Op::state;
         return k;
       }() << ";\nvoid state_words(const State* s, int32_t* words);\n"
    << "void step(State* s, const Inputs* in, Outputs* out);\n\n}  // namespace " << config.name << "\n\n#endif\n";
  return h.str();
}

std::string source_text(const EstimatorConfig& config, const Emission& e, const mathfn::QuantizedCoefficients& c) {
  const ir::Graph& g = e.step.graph;
  std::ostringstream s;
  s << "/* Generated by mpo generate: do not edit. See " << config.name << ".hpp for provenance. */\n#include \""
    << config.name << ".hpp\"\n\nnamespace " << config.name << " {\n\nnamespace {\n\n"
    << table_literal("sin", c.sin) << table_literal("cos", c.cos) << table_literal("atan", c.atan) << "\n"
    << unrolled_polynomial("sin", c.sin) << unrolled_polynomial("cos", c.cos) << unrolled_polynomial("atan", c.atan)
    << "const mpo_step::math_tables tables = {\n  {sin_coeff, sin_q, " << c.sin.coeff.size()
    << ", &sin_polynomial},\n  {cos_coeff, cos_q, " << c.cos.coeff.size() << ", &cos_polynomial},\n  {atan_coeff, atan_q, "
    << c.atan.coeff.size() << ", &atan_polynomial}};\n\n}  // namespace\n\n";
  const int init_counters = std::max(1, e.step_formats.init.saturation_counters);
  s << "void init(State* s, const Inputs* in) {\n"
    << "  uint16_t init_saturations[" << init_counters << "];  /* the alignment's clamps, not the step's */\n"
    << "  for (int i = 0; i < " << init_counters << "; ++i) init_saturations[i] = 0;\n"
    << "  s->unexpected_overflows = 0;\n"
    << ir::emit_function_body(e.step.init, e.step_formats.init, init_interface(e.step, e.step_formats))
    << "  for (int i = 0; i < " << std::max(1, e.formats.saturation_counters) << "; ++i) s->saturations[i] = 0;\n"
    << "}\n\n";
  s << "void state_words(const State* s, int32_t* words) {\n";
  int k = 0;
  for (const ir::Node& n : g.nodes())
    if (n.op == ir::Op::state) s << "  words[" << k++ << "] = s->" << c_name(n.name) << ";\n";
  s << "}\n\n";
  const size_t flags = status_flag_count();
  const int counters = std::max(1, e.formats.saturation_counters);
  s << "void step(State* s, const Inputs* in, Outputs* out) {\n  int32_t flags[" << flags << "];\n"
    << ir::emit_function_body(g, e.formats, step_interface(e.step))
    << "  const uint32_t total = mpo_step::counter_total(s->unexpected_overflows, s->saturations, " << counters
    << ");\n"
    << "  out->saturations = static_cast<uint16_t>(total > 0xFFFFu ? 0xFFFFu : total);\n"
    << "  out->status = static_cast<uint16_t>((total != 0u ? " << (1u << flags) << "u : 0u)";
  /* One term per flag with constant indices, not a loop: a 32-bit core then keeps the
     flags in registers (the loop kept them in memory: 30 Cortex-M3 instructions a step). */
  for (size_t f = 0; f < flags; ++f) s << " |\n      (flags[" << f << "] != 0 ? " << (1u << f) << "u : 0u)";
  s << ");\n}\n\n}  // namespace " << config.name << "\n";
  return s.str();
}

std::string qformats_csv(const ir::Graph& g, const ir::FixedFormats& f) {
  std::ostringstream s;
  s << "signal,min,max,n,headroom_bits,source\n" << std::setprecision(17);
  for (const int id : g.live_nodes()) {
    const ir::NodeFormat& nf = f.nodes[static_cast<size_t>(id)];
    const ir::NodeRange& r = f.ranges[static_cast<size_t>(id)];
    if (g.node(id).op == ir::Op::constant) continue;
    const double magnitude = r.range.magnitude();
    const double headroom = magnitude > 0.0 ? std::log2(std::ldexp(1.0, 31 - nf.n) / magnitude) : 31.0;
    s << ir::label_of(g, id) << "," << r.range.lo << "," << r.range.hi << "," << nf.n << "," << std::setprecision(4)
      << headroom << std::setprecision(17) << "," << (nf.boolean ? "boolean" : ir::to_string(r.source)) << "\n";
  }
  return s.str();
}

}  // namespace

std::vector<GeneratedFile> generate_configuration(const EstimatorConfig& config, const GeneratorInputs& inputs) {
  Emission e;
  e.step = ir::build_step_graph(config);
  e.hash = config_content_hash(config);
  const std::filesystem::path profile_path = std::filesystem::path(inputs.profiles_dir) / (config.name + ".csv");
  if (!inputs.profiles_dir.empty() && std::filesystem::exists(profile_path)) {
    e.profile = profile::read_profile(profile_path.string());
    e.profile_name = config.name + ".csv";
  }
  e.step_formats = ir::choose_step_formats(e.step, fixed_point_options(config), e.profile.step, e.profile.init);
  e.formats = e.step_formats.step;
  const mathfn::QuantizedCoefficients coefficients = mathfn::quantize(mathfn::load_math_function_data(inputs.mathfn_dir));
  std::vector<GeneratedFile> files;
  files.push_back({config.name + "/" + config.name + ".hpp", header_text(config, e, inputs)});
  files.push_back({config.name + "/" + config.name + ".cpp", source_text(config, e, coefficients)});
  files.push_back({config.name + "/qformats.csv", qformats_csv(e.step.graph, e.formats)});
  for (const char* header : kRuntimeHeaders)
    files.push_back({std::string("common/") + header, read_file(inputs.runtime_dir + "/" + header)});
  return files;
}

void write_generated(const std::vector<GeneratedFile>& files, const std::string& out_dir) {
  for (const GeneratedFile& f : files) {
    const std::filesystem::path path = std::filesystem::path(out_dir) / f.path;
    std::filesystem::create_directories(path.parent_path());
    write_file_atomically(path.string(), [&](std::ostream& o) { o << f.content; });
  }
}

}  // namespace mpo::codegen
