// libFuzzer: the scenario parser (config::parse_scenario). Any text is either refused with a
// ScenarioError or accepted; what is accepted resolves (config::to_yaml) to a scenario that is
// accepted again and resolves to the same text. Anything else (a crash, another exception, a
// sanitizer report, a different resolution) is a finding.
#include "upwash/config/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string resolved;
  try {
    resolved = upwash::config::to_yaml(upwash::config::parse_scenario(text, "fuzz.yaml"));
  } catch (const upwash::config::ScenarioError&) {
    return 0;  // refused, as it should be when bad
  }
  try {
    const std::string again = upwash::config::to_yaml(upwash::config::parse_scenario(resolved, "resolved.yaml"));
    if (again != resolved) {
      std::fprintf(stderr, "resolved scenario does not resolve to itself:\n%s\n---\n%s\n", resolved.c_str(),
                   again.c_str());
      std::abort();
    }
  } catch (const upwash::config::ScenarioError& e) {
    std::fprintf(stderr, "accepted, but its resolution is refused: %s\n%s\n", e.what(), resolved.c_str());
    std::abort();
  }
  return 0;
}
