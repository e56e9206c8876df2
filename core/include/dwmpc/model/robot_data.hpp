#pragma once
// Workspace of the rigid-body algorithms for one model. Allocated once; the algorithms
// only write into it, so the per-tick hot path does not touch the heap.

#include <Eigen/Cholesky>
#include <dwmpc/model/robot_model.hpp>
#include <vector>

namespace dwmpc {

struct RobotData {
  explicit RobotData(const RobotModel& model);

  // kinematics (forwardKinematics)
  std::vector<Transform> oMb;                  // world pose of each body
  Eigen::Matrix<double, 6, Eigen::Dynamic> S;  // world motion subspace = whole-body Jacobian (origin)
  std::vector<Mat6> oI;                        // world spatial inertia of each body
  std::vector<Vec6> ov;                        // world twist of each body
  Vec6 v_base_translation = Vec6::Zero();      // twist after the base's translation group

  // dynamics (rnea, crba)
  std::vector<Vec6> oa;                    // world spatial acceleration (gravity included as a0 = -g)
  Vec6 a_world = Vec6::Zero();             // a0 = -g: acceleration of the world frame
  Vec6 a_base_translation = Vec6::Zero();  // acceleration after the base's translation group
  std::vector<Vec6> h;                     // momentum oI * ov
  std::vector<Vec6> Ia;                    // oI * oa
  std::vector<Vec6> f;                     // net body wrench oI oa + ov x* h - external
  std::vector<Vec6> F;                     // subtree wrench
  std::vector<Vec6> fext;                  // external wrench on each body
  std::vector<Mat6> Ic;                    // composite inertia of each subtree
  std::vector<Vec3> contact_points;        // world positions of the contact frames of the last call
  VecX tau;                                // rnea output (nv)
  VecX ddq;                                // forwardDynamics output (nv)
  MatX M;                                  // joint-space inertia (nv x nv)
  Eigen::LLT<MatX> M_llt;

  // derivatives (rneaDerivatives)
  std::vector<Vec6> dF;   // scratch: derivative of subtree wrenches for one column
  MatX dtau_dq, dtau_dv;  // nv x nv; only the requested columns are written
};

}  // namespace dwmpc
