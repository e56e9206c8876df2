#pragma once
// Split definitions (configs/splits/*.toml): how the robot is divided into subsystems at
// run time, and which backend serves each. Every subsystem keeps the floating base;
// joints and contact frames are named as in the URDF, each in exactly one subsystem.
//
//   [subsystems.front]
//   joints = ["FL_hip_joint", ...]      # or joint_prefixes = ["FL_", "FR_"]
//   contacts = ["FL_foot", "FR_foot"]  # a flat foot's name: its sole's four corners
//   backend = "sqp"
//   owns_base = true                    # false: base motion from the consensus (an arm)
//   [subsystems.front.options]          # passed to the backend by name
//   max_iterations = 50
//   [consensus]                         # ConsensusSettings, all optional
//   rho = 2.0, sigma = 1.0, tolerance = 1e-3, max_iterations = 50, local = "newton_step"

#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/solver/subsystem_solver.hpp>
#include <dwmpc/subsystems/consensus_settings.hpp>
#include <string>
#include <vector>

namespace dwmpc {

struct SubsystemSpec {
  std::string name;
  std::vector<std::string> joints, contacts;  // URDF names, as written
  bool all_contacts = false;                  // contacts = "all": every contact of the problem
  std::string backend = "sqp";
  SolverOptions options;
  bool owns_base = true;  // false: the base motion is a parameter (OcpProblem, own_base)
  // Resolved against a model by resolveSplit():
  std::vector<int> joint_indices;    // 0..nj-1
  std::vector<int> contact_indices;  // into the problem's contact frames
};

struct SplitConfig {
  std::string file;
  std::vector<SubsystemSpec> subsystems;  // in name order
  ConsensusSettings consensus;
};

/// Reads the file; joint_prefixes are kept to be expanded by resolveSplit.
SplitConfig loadSplitConfig(const std::string& path);

/// Resolves names against the model and the problem's contact frames, and checks that
/// every moving joint and every contact is in exactly one subsystem. Errors name the
/// file, the subsystem and the name, and suggest the closest names.
void resolveSplit(SplitConfig& split, const RobotModel& model,
                  const std::vector<std::string>& contact_frames);

}  // namespace dwmpc
