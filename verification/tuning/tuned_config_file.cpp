#include "tuning/tuned_config_file.hpp"

#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "model/config/checked_config_file.hpp"

namespace mpo::tuning {

namespace {

// The table at the dotted key's parent, made when the file did not have it.
toml::table& parent_table(toml::table& root, const std::string& key, std::string* leaf) {
  toml::table* t = &root;
  std::string rest = key;
  for (size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const std::string part = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    if (!t->contains(part)) t->insert(part, toml::table{});
    toml::table* next = (*t)[part].as_table();
    if (next == nullptr) throw std::invalid_argument("tuned configuration: '" + part + "' of key '" + key + "' is not a table");
    t = next;
  }
  *leaf = rest;
  return *t;
}

}  // namespace

std::string tuned_config_text(const std::string& source, const std::string& name,
                              const std::vector<TunableParameter>& params, const std::vector<double>& values,
                              const std::string& header) {
  toml::table root;
  try {
    root = toml::parse_file(source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(source + ": cannot re-read the configuration: " + std::string(e.description()));
  }
  root.insert_or_assign("name", name);
  for (size_t i = 0; i < params.size(); ++i) {
    std::string leaf;
    toml::table& t = parent_table(root, params[i].key, &leaf);
    if (params[i].array_size == 0) {
      t.insert_or_assign(leaf, values[i]);
    } else {
      toml::array a;
      for (int k = 0; k < params[i].array_size; ++k) a.push_back(values[i]);
      t.insert_or_assign(leaf, a);
    }
  }
  std::ostringstream out;
  out << header << root << "\n";
  return out.str();
}

void write_tuned_config(const std::string& path, const std::string& text) { write_checked_config(path, text); }

}  // namespace mpo::tuning
