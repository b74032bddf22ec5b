// upwash-lab params: every scenario key with its unit, default, range and help, from the parameter
// tables themselves (docs/PARAMETERS.md is `upwash-lab params --markdown`; a test checks).
#include "lab.hpp"

#include "upwash/config/scenario.hpp"

#include <iostream>

namespace upwash::lab {

void add_params_command(CLI::App& app, int& exit_code) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("params", "List every scenario key (unit, default, range, help)");
  cmd->add_flag("--markdown", *markdown, "print the Markdown tables of docs/PARAMETERS.md");
  cmd->callback([markdown, &exit_code] {
    if (*markdown) {
      std::cout << config::parameters_markdown();
    } else {
      for (const params::ParameterSet& set : config::parameter_sets()) {
        std::cout << set.name << ": " << set.title << "\n";
        for (const params::RowInfo& r : set.rows)
          std::cout << "  " << r.key << " = " << r.default_text << (r.unit.empty() ? "" : " [" + r.unit + "]")
                    << (r.range.empty() ? "" : " (" + r.range + ")") << "  -- " << r.help << "\n";
      }
    }
    exit_code = 0;
  });
}

}  // namespace upwash::lab
