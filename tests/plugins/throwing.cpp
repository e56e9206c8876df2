// A plugin whose setup throws: the registry's wrapper must turn that into a PluginError
// naming this file, and its solve errors into a status.
#include <dwmpc/plugin.hpp>
#include <stdexcept>

namespace {
class Throwing : public dwmpc::SubsystemSolver {
 public:
  std::string name() const override { return "throwing"; }
  void setOptions(const dwmpc::SolverOptions&) override {}
  void setup(dwmpc::StageNlp&) override { throw std::runtime_error("this backend always fails in setup"); }
  dwmpc::SolverStatus rtiStep(dwmpc::OcpTrajectory&) override { throw std::runtime_error("boom"); }
  dwmpc::SolverStatus solve(dwmpc::OcpTrajectory&) override { throw std::runtime_error("boom"); }
  void resetWarmStart() override {}
  const dwmpc::SolverStatistics& statistics() const override { return stats_; }

 private:
  dwmpc::SolverStatistics stats_;
};
}  // namespace

DWMPC_REGISTER_BACKEND(Throwing, "throwing")
