#include "backtoback/step_plugin.hpp"

#include <dlfcn.h>

#include <memory>
#include <stdexcept>

#include "backtoback/plugin/step_plugin_abi.hpp"

namespace mpo::verify {

namespace {

// The loaded object; unloaded when the last State made from it is gone.
class Library {
 public:
  explicit Library(const std::string& path) : handle_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (handle_ == nullptr)
      throw std::runtime_error(path + ": cannot load the configuration's shared object: " + last_error() +
                               " (a cached object can be removed: it is compiled again)");
  }
  ~Library() { dlclose(handle_); }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  void* symbol(const char* name) const { return dlsym(handle_, name); }

 private:
  static std::string last_error() {
    const char* e = dlerror();
    return e ? e : "unknown error";
  }
  void* handle_;
};

const plugin::StepTable& checked_table(const Library& library, const std::string& path, const std::string& name) {
  void* entry = library.symbol(plugin::kEntrySymbol);
  if (entry == nullptr) throw std::runtime_error(path + ": no " + std::string(plugin::kEntrySymbol) + " (not an mpo step object)");
  const plugin::StepTable* t = reinterpret_cast<plugin::EntryFunction>(entry)();
  const auto refuse = [&](const std::string& why) {
    throw std::runtime_error(path + ": " + why + " (an object built against other sources; remove it to rebuild)");
  };
  if (t == nullptr || t->abi_version != plugin::kAbiVersion)
    refuse("ABI version " + std::to_string(t ? t->abi_version : -1) + ", expected " + std::to_string(plugin::kAbiVersion));
  if (t->sensor_counts_bytes != sizeof(SensorCounts)) refuse("another SensorCounts");
  if (t->name == nullptr || name != t->name)
    refuse("configuration '" + std::string(t->name ? t->name : "") + "', expected '" + name + "'");
  return *t;
}

GeneratedStep make_plugin_step(const std::shared_ptr<const Library>& library, const plugin::StepTable& t) {
  // The deleter holds the library, so the State goes before the code that frees it.
  std::shared_ptr<void> state(t.create(), [library, destroy = t.destroy](void* s) { destroy(s); });
  const plugin::StepTable* table = &t;
  GeneratedStep g;
  g.name = t.name;
  g.state_bytes = t.state_bytes;
  g.attitude_q.assign(t.attitude_q, t.attitude_q + t.attitude_count);
  g.init = [state, table](const SensorCounts& c) { table->init(state.get(), &c); };
  g.step = [state, table](const SensorCounts& c) {
    std::vector<int32_t> words(static_cast<std::size_t>(table->attitude_count + 2));
    table->step(state.get(), &c, words.data());
    return words;
  };
  g.state_words = [state, table] {
    std::vector<int32_t> w(static_cast<std::size_t>(table->state_count));
    table->state_words(state.get(), w.data());
    return w;
  };
  g.counters = [state, table] {
    std::vector<uint16_t> c(static_cast<std::size_t>(table->counter_count));
    table->counters(state.get(), c.data());
    return c;
  };
  return g;
}

}  // namespace

std::function<GeneratedStep()> step_plugin_factory(const std::string& path, const std::string& expected_name) {
  auto library = std::make_shared<const Library>(path);
  const plugin::StepTable& table = checked_table(*library, path, expected_name);
  return [library, t = &table] { return make_plugin_step(library, *t); };
}

}  // namespace mpo::verify
