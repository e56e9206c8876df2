// libFuzzer harness: the problem file reader and, when it accepts, the problem's build
// (its URDF, contacts, nominal posture). Any input must be accepted or refused with a
// ConfigError or ModelError.
#include <spdlog/spdlog.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/model/model_error.hpp>
#include <filesystem>

#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  spdlog::set_level(spdlog::level::off);
  // In a problems/ folder beside a link to the shipped robots, so that the shipped
  // problems' relative robot paths (../robots/...) resolve.
  static const std::string problems = [] {
    const std::string root = "/tmp/dwmpc_fuzz_problem_" + std::to_string(::getpid());
    std::filesystem::create_directories(root + "/problems");
    std::error_code ec;
    std::filesystem::create_directory_symlink(DWMPC_CONFIG_DIR "/robots", root + "/robots", ec);
    return root + "/problems";
  }();
  const dwmpc::fuzz::InputFile file(data, size, ".problem.toml", problems);
  try {
    const dwmpc::ProblemConfig config = dwmpc::loadProblemConfig(file.path());
    (void)dwmpc::buildProblem(config);
  } catch (const dwmpc::ConfigError&) {
  } catch (const dwmpc::ModelError&) {
  }
  return 0;
}
