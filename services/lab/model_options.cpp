#include "model_options.hpp"

#include "upwash/params/table.hpp"

#include <stdexcept>

namespace upwash::lab {
namespace {

/// "key, key=a|b, ..." of a table, for --help.
template <class T>
std::string key_list(const params::Table<T>& table) {
  std::vector<std::string> keys;
  for (const auto& row : table.rows())
    keys.push_back(row.key + (row.unit.empty() && !row.range.empty() ? "=" + row.range : ""));
  return params::join(keys);
}

}  // namespace

void ModelSetup::add_option(CLI::App& cmd) {
  cmd.add_option("--set", assignments,
                 "NAME=VALUE: a wake-model option (" + key_list(aero::wake_options_table()) + ") or the aircraft's " +
                     key_list(aero::aircraft_table()) + "; repeatable (`upwash-lab params` lists units and ranges)");
}

void ModelSetup::apply() {
  params::Assignments source(assignments, "--set ");
  std::vector<std::string> valid = aero::aircraft_table().keys();
  for (const std::string& key : aero::wake_options_table().keys()) valid.push_back(key);
  source.set_valid_keys(params::join(valid));
  aero::aircraft_table().read(aircraft, source);
  aero::wake_options_table().read(wake, source);
  source.finish();
}

}  // namespace upwash::lab
