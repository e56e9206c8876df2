// The MPC's base reference: commanded to stand, it starts over the stance feet (a push or
// a creep is undone); commanded to move, it starts where the base is measured.
#include <gtest/gtest.h>

#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <dwmpc/subsystems/mpc_controller.hpp>

#include "consensus_test_case.hpp"

using namespace dwmpc;
using namespace dwmpc::consensus_test;

namespace {

struct StandingMpc {
  StandingMpc()
      : s("problems/quadruped_stand.toml", "splits/quadruped_front_back.toml"),
        d(makeDistributed(*s.built.ocp, s.split, registry)),
        q_nom(s.built.ocp->initialConfiguration()),
        mpc(*s.built.model, *d.engine, s.config.gait, s.built.command, q_nom.tail(s.built.model->nj),
            referenceStartAt(*s.built.model, s.built.contacts, q_nom), s.config.dt) {
    mpc.start(q_nom, VecX::Zero(s.built.model->nv), s.centralSolution(), 3);
  }
  /// The measured pose: the base where it stood, every hip pitched back, so that the feet
  /// stand ahead of where the nominal pose has them under the base.
  VecX leaningPose() const {
    VecX q = q_nom;
    for (int leg = 0; leg < 4; ++leg) q[7 + 3 * leg + 1] -= 0.15;
    return q;
  }
  /// Where the nominal pose puts the base over the feet of q, computed here on its own.
  Vec3 baseOverFeet(const VecX& q) const {
    const RobotModel& m = *s.built.model;
    RobotData data(m);
    forwardKinematics(m, data, q);
    RobotData nominal(m);
    forwardKinematics(m, nominal, q_nom);
    Vec3 sum = Vec3::Zero();
    for (int f : s.built.contacts)
      sum += framePlacement(m, data, f).p - (framePlacement(m, nominal, f).p - q_nom.head<3>());
    return sum / static_cast<double>(s.built.contacts.size());
  }
  SolverRegistry registry;
  Case s;
  DistributedProblem d;
  VecX q_nom;
  MpcController mpc;
};

}  // namespace

TEST(MpcReferences, StandingTheBaseReferenceStartsOverTheStanceFeet) {
  StandingMpc t;
  const VecX q = t.leaningPose();
  const Vec3 expected = t.baseOverFeet(q);
  ASSERT_GT(std::abs(expected.x() - q[0]), 0.02) << "the pose must move the feet under the base";
  t.mpc.update(0.01, q, VecX::Zero(t.s.built.model->nv));
  const NodeReference& r0 = t.d.problems[0]->references().front();
  EXPECT_NEAR(r0.base_position.x(), expected.x(), 1e-9);
  EXPECT_NEAR(r0.base_position.y(), expected.y(), 1e-9);
}

TEST(MpcReferences, MovingTheBaseReferenceStartsWhereTheBaseIs) {
  StandingMpc t;
  MotionCommand walk = t.s.built.command;
  walk.base_velocity.x() = 0.2;
  t.mpc.setCommand(walk);
  const VecX q = t.leaningPose();
  t.mpc.update(0.01, q, VecX::Zero(t.s.built.model->nv));
  const NodeReference& r0 = t.d.problems[0]->references().front();
  EXPECT_NEAR(r0.base_position.x(), q[0], 1e-9);
  EXPECT_NEAR(r0.base_position.y(), q[1], 1e-9);
}
