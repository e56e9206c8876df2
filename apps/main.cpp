// The dwmpc command line.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <dwmpc/model/model_error.hpp>
#include <iostream>

#include "compare_command.hpp"
#include "model_commands.hpp"
#include "report_command.hpp"
#include "robot_init/robot_init_command.hpp"
#include "sim_command.hpp"
#include "solve_command.hpp"
#include "study_command.hpp"
#include "suite_command.hpp"

int main(int argc, char** argv) {
  // Line-buffered even into a pipe or a log: what was printed before a failure is not lost.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Log messages (warnings about a model, progress details) to standard error: standard
  // output carries the results, e.g. the one JSON object of --json.
  spdlog::set_default_logger(spdlog::stderr_color_mt("dwmpc"));
  CLI::App app{"dwmpc: distributed whole-body model predictive control for legged robots"};
  app.require_subcommand(1);
  app.add_flag_function(
      "-v,--verbose", [](std::int64_t) { spdlog::set_level(spdlog::level::debug); }, "Log debug messages");
  dwmpc::app::addModelCommands(app);
  dwmpc::app::addRobotCommands(app);
  dwmpc::app::addSolveCommand(app);
  dwmpc::app::addCompareCommand(app);
  dwmpc::app::addStudyCommand(app);
  dwmpc::app::addSimCommand(app);
  dwmpc::app::addSuiteCommand(app);
  dwmpc::app::addReportCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
