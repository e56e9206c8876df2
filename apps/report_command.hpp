#pragma once
// `dwmpc report`: one shareable Markdown report from the output directories of compare,
// study convergence, suite and sim (their summaries and figures, and the machine they ran on).
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addReportCommand(CLI::App& app);

}  // namespace dwmpc::app
