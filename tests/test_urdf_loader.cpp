// URDF loading: fixed-joint merging, root handling, locked joints, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <dwmpc/model/model_error.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

const char* kInertia = "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"/>";

std::string armWith(const std::string& extra_links, const std::string& pole_inertial) {
  return std::string("<robot name=\"arm\"><link name=\"world\"/>") +
         "<joint name=\"shoulder\" type=\"revolute\"><parent link=\"world\"/><child link=\"pole\"/>"
         "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"3\"/></joint>"
         "<link name=\"pole\">" +
         pole_inertial + "</link>" + extra_links + "</robot>";
}

std::string goodPole() {
  return std::string("<inertial><origin xyz=\"0 0 -0.5\"/><mass value=\"1\"/>") + kInertia + "</inertial>";
}

}  // namespace

TEST(UrdfLoader, FixedJointsAreMergedWithCombinedInertia) {
  // A 2 kg cube at the pole's origin welded on (rotated 90 deg about z); the merged body
  // must carry both masses, their common centre of mass and the parallel-axis inertia.
  const std::string weld =
      "<joint name=\"weld\" type=\"fixed\"><parent link=\"pole\"/><child link=\"weight\"/>"
      "<origin xyz=\"0.2 0 0\" rpy=\"0 0 1.5707963267948966\"/></joint>"
      "<link name=\"weight\"><inertial><mass value=\"2\"/>"
      "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.3\"/></inertial></link>";
  const RobotModel model = loadUrdfString(armWith(weld, goodPole()), "weld.urdf");
  ASSERT_EQ(model.bodies.size(), 2u);
  const Body& b = model.bodies[1];
  EXPECT_NEAR(b.mass, 3.0, 1e-15);
  const Vec3 c1(0, 0, -0.5), c2(0.2, 0, 0);
  const Vec3 c = (1.0 * c1 + 2.0 * c2) / 3.0;
  EXPECT_LT((b.com - c).norm(), 1e-15);
  Mat3 I2;  // the weight's inertia rotated by 90 deg about z: x and y swap
  I2 << 0.2, 0, 0, 0, 0.1, 0, 0, 0, 0.3;
  auto shift = [](double m, const Vec3& d) {
    return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  };
  const Mat3 expected =
      Mat3(Vec3(0.01, 0.02, 0.03).asDiagonal()) + shift(1.0, c1 - c) + I2 + shift(2.0, c2 - c);
  EXPECT_LT((b.inertia - expected).cwiseAbs().maxCoeff(), 1e-14);
  // Both links stay available as frames on the same body.
  EXPECT_EQ(model.frames[model.frameId("weight")].body, 1);
  EXPECT_LT((model.frames[model.frameId("weight")].placement.p - c2).norm(), 1e-15);
}

TEST(UrdfLoader, StrayRootIsIgnoredWithAWarningNamingIt) {
  const std::string stray = "<link name=\"base\"/>";
  const RobotModel model = loadUrdfString(armWith(stray, goodPole()), "stray.urdf");
  EXPECT_EQ(model.nj, 1);
  ASSERT_FALSE(lastUrdfWarnings().empty());
  EXPECT_NE(lastUrdfWarnings()[0].find("'base'"), std::string::npos);
  EXPECT_NE(lastUrdfWarnings()[0].find("stray.urdf"), std::string::npos);
}

TEST(UrdfLoader, TwoConnectedRootsNeedAChoice) {
  const std::string second =
      "<link name=\"other_root\"/><joint name=\"j2\" type=\"revolute\"><parent "
      "link=\"other_root\"/><child link=\"other\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" "
      "upper=\"1\" effort=\"1\" velocity=\"1\"/></joint><link name=\"other\">" +
      goodPole() + "</link>";
  const std::string xml = armWith(second, goodPole());
  const std::string msg = test::messageOf<ModelError>([&] { loadUrdfString(xml, "two_roots.urdf"); });
  EXPECT_NE(msg.find("two_roots.urdf"), std::string::npos);
  EXPECT_NE(msg.find("'other_root'"), std::string::npos);
  EXPECT_NE(msg.find("'world'"), std::string::npos);
  UrdfOptions o;
  o.root_link = "other_root";
  o.base = BaseChoice::Fixed;
  const RobotModel model = loadUrdfString(xml, "two_roots.urdf", o);
  EXPECT_EQ(model.jointNames(), std::vector<std::string>{"j2"});
}

TEST(UrdfLoader, RootChoiceAndBaseType) {
  UrdfOptions o;
  o.root_link = "pole";
  const RobotModel model = loadUrdfString(armWith("", goodPole()), "arm.urdf", o);
  EXPECT_EQ(model.base, BaseType::Floating);  // not named world
  EXPECT_EQ(model.nv, 6);
  o.base = BaseChoice::Fixed;
  o.root_link.clear();
  EXPECT_EQ(loadUrdfString(armWith("", goodPole()), "arm.urdf", o).nv, 1);
}

TEST(UrdfLoader, JointsMovingOnlyMasslessLinksAreLockedWithAWarning) {
  // A finger without an inertial on a massive arm: its joint would make M singular.
  const std::string urdf =
      "<robot name=\"m\"><link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" "
      "izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link><link name=\"arm\"><inertial><mass "
      "value=\"0.5\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" "
      "iyz=\"0\"/></inertial>"
      "</link><link name=\"finger\"/><link name=\"tip\"/>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 1 0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/></joint>"
      "<joint name=\"jf\" type=\"revolute\"><parent link=\"arm\"/><child link=\"finger\"/><axis xyz=\"0 1 "
      "0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/></joint>"
      "<joint name=\"jt\" type=\"prismatic\"><parent link=\"finger\"/><child link=\"tip\"/><axis xyz=\"1 0 "
      "0\"/>"
      "<limit lower=\"0\" upper=\"0.1\" effort=\"10\" velocity=\"5\"/></joint></robot>";
  const RobotModel model = loadUrdfString(urdf, "gripper.urdf");
  EXPECT_EQ(model.jointNames(), std::vector<std::string>{"j1"});
  EXPECT_TRUE(model.hasFrame("tip")) << "a locked link stays a frame";
  std::string warnings;
  for (const auto& w : lastUrdfWarnings()) warnings += w + "\n";
  EXPECT_NE(
      warnings.find("joint 'jf' moves only links without mass or inertia (link 'finger' and below): locked"),
      std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find("joint 'jt'"), std::string::npos) << warnings;
}

TEST(UrdfLoader, LockedJointsBecomeFixed) {
  const RobotModel full = loadUrdf(test::robotPath("quadruped"));
  UrdfOptions o;
  o.keep_joints = {"FL_hip_joint", "FL_thigh_joint", "FL_calf_joint"};
  o.locked_positions["FR_calf_joint"] = -1.5;
  const RobotModel model = loadUrdf(test::robotPath("quadruped"), o);
  EXPECT_EQ(model.nj, 3);
  EXPECT_NEAR(model.totalMass(), full.totalMass(), 1e-12);
  EXPECT_TRUE(model.hasFrame("FR_foot"));
  UrdfOptions bad;
  bad.keep_joints = {"FL_hip_jiont"};
  const std::string msg = test::messageOf<ModelError>([&] { loadUrdf(test::robotPath("quadruped"), bad); });
  EXPECT_NE(msg.find("quadruped.urdf"), std::string::npos);
  EXPECT_NE(msg.find("'FL_hip_jiont'"), std::string::npos);
  EXPECT_NE(msg.find("'FL_hip_joint'"), std::string::npos) << "suggests the closest name: " << msg;
}

TEST(UrdfLoader, MeshesAndPackageUrisDoNotStopALoad) {
  const std::string visual =
      "<link name=\"tool\"><visual><geometry><mesh "
      "filename=\"package://nowhere/meshes/tool.dae\"/></geometry>"
      "</visual><collision><geometry><mesh filename=\"/absolute/missing.stl\"/></geometry></collision>"
      "<inertial><mass value=\"0.1\"/>" +
      std::string(kInertia) +
      "</inertial></link>"
      "<joint name=\"tool_joint\" type=\"continuous\"><parent link=\"pole\"/><child link=\"tool\"/>"
      "<axis xyz=\"0 0 1\"/></joint>";
  const RobotModel model = loadUrdfString(armWith(visual, goodPole()), "meshes.urdf");
  EXPECT_EQ(model.nj, 2);
  EXPECT_LT(model.bodies[2].lower, -1e19);  // continuous: unbounded
}

TEST(UrdfLoader, MissingFile) {
  const std::string msg = test::messageOf<ModelError>([] { loadUrdf("/no/such/robot.urdf"); });
  EXPECT_NE(msg.find("/no/such/robot.urdf"), std::string::npos);
}

TEST(UrdfLoader, MalformedXmlNamesFileAndLine) {
  const std::string path =
      test::writeTemp("malformed.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  const std::string msg = test::messageOf<ModelError>([&] { loadUrdf(path); });
  EXPECT_NE(msg.find(path), std::string::npos);
  EXPECT_NE(msg.find("malformed XML"), std::string::npos);
}

TEST(UrdfLoader, NotAUrdf) {
  const std::string msg = test::messageOf<ModelError>([] { loadUrdfString("<mujoco/>", "scene.xml"); });
  EXPECT_NE(msg.find("scene.xml: no <robot> element"), std::string::npos);
}

TEST(UrdfLoader, UnknownFrameAndJointNames) {
  const RobotModel model = loadUrdf(test::robotPath("quadruped"));
  std::string msg = test::messageOf<ModelError>([&] { model.frameId("FL_fot"); });
  EXPECT_NE(msg.find("quadruped.urdf"), std::string::npos);
  EXPECT_NE(msg.find("'FL_fot'"), std::string::npos);
  EXPECT_NE(msg.find("'FL_foot'"), std::string::npos);
  msg = test::messageOf<ModelError>([&] { model.jointIndex("knee"); });
  EXPECT_NE(msg.find("'knee'"), std::string::npos);
}

TEST(UrdfLoader, NegativeMassNamesTheLink) {
  const std::string pole = std::string("<inertial><mass value=\"-2\"/>") + kInertia + "</inertial>";
  const std::string msg = test::messageOf<ModelError>([&] { loadUrdfString(armWith("", pole), "neg.urdf"); });
  EXPECT_NE(msg.find("neg.urdf: link 'pole' <inertial> <mass value=\"-2\">: -2 is out of range"),
            std::string::npos)
      << msg;
}

TEST(UrdfLoader, InertiaThatIsNotPositiveDefiniteNamesTheLink) {
  for (const char* inertia :
       {"<inertia ixx=\"-0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"/>",
        "<inertia ixx=\"0.01\" ixy=\"0.5\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"/>",
        "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"-0.01\" iyz=\"0\" izz=\"-0.5\"/>"}) {
    const std::string pole = std::string("<inertial><mass value=\"1\"/>") + inertia + "</inertial>";
    const std::string msg =
        test::messageOf<ModelError>([&] { loadUrdfString(armWith("", pole), "inertia.urdf"); });
    EXPECT_NE(msg.find("inertia.urdf: link 'pole' <inertial> <inertia>: not positive definite"),
              std::string::npos)
        << msg;
  }
}

TEST(UrdfLoader, UnphysicalButDefiniteInertiaIsAWarning) {
  // Principal moments violating A + B >= C: positive definite, so it loads, balanced as
  // MuJoCo's balanceinertia would (the largest raised to the sum), and the user is told.
  const std::string pole =
      std::string("<inertial><mass value=\"1\"/>") +
      "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.5\"/></inertial>";
  const RobotModel model = loadUrdfString(armWith("", pole), "triangle.urdf");
  EXPECT_EQ(model.nj, 1);
  ASSERT_FALSE(lastUrdfWarnings().empty());
  EXPECT_NE(lastUrdfWarnings()[0].find("triangle.urdf: link 'pole'"), std::string::npos);
  EXPECT_NE(lastUrdfWarnings()[0].find("raised to the sum"), std::string::npos);
  const Eigen::SelfAdjointEigenSolver<Mat3> es(model.bodies[1].inertia);
  EXPECT_NEAR(es.eigenvalues()[2], es.eigenvalues()[0] + es.eigenvalues()[1], 1e-15);
}

TEST(UrdfLoader, RoundOffNegativeMomentIsZeroWithAWarningALargerOneAnError) {
  // -1e-11 against a trace of 2e-4 (a CAD export's -0.000000) loads, taken as 0;
  // -1e-5 is a real error in the file.
  auto pole = [](const char* izz) {
    return std::string(
               "<inertial><mass value=\"1\"/><inertia ixx=\"1.4e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1.4e-4\" "
               "iyz=\"0\" izz=\"") +
           izz + "\"/></inertial>";
  };
  const RobotModel model = loadUrdfString(armWith("", pole("-1e-11")), "roundoff.urdf");
  ASSERT_FALSE(lastUrdfWarnings().empty());
  EXPECT_NE(
      lastUrdfWarnings()[0].find("roundoff.urdf: link 'pole' <inertial> <inertia>: principal moments -1e-11"),
      std::string::npos)
      << lastUrdfWarnings()[0];
  EXPECT_NE(lastUrdfWarnings()[0].find("taken as 0"), std::string::npos);
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Mat3>(model.bodies[1].inertia).eigenvalues().minCoeff(), 0.0);
  const std::string msg =
      test::messageOf<ModelError>([&] { loadUrdfString(armWith("", pole("-1e-5")), "negative.urdf"); });
  EXPECT_NE(msg.find("negative.urdf: link 'pole' <inertial> <inertia>: not positive definite"),
            std::string::npos)
      << msg;
}

TEST(UrdfLoader, AnInertiaWithoutMassIsLeftOutWithAWarning) {
  // A welded foot of mass 0 that still states an inertia (as Bolt's URDF does): a body
  // without mass has no inertia, and MuJoCo leaves it out too; the merged body is the pole.
  const std::string foot =
      "<joint name=\"ankle\" type=\"fixed\"><parent link=\"pole\"/><child link=\"foot\"/></joint>"
      "<link name=\"foot\"><inertial><mass value=\"0\"/>"
      "<inertia ixx=\"5.7e-7\" ixy=\"0\" ixz=\"0\" iyy=\"8.4e-7\" iyz=\"0\" "
      "izz=\"5.3e-7\"/></inertial></link>";
  const RobotModel with = loadUrdfString(armWith(foot, goodPole()), "foot.urdf");
  ASSERT_EQ(lastUrdfWarnings().size(), 1u);
  EXPECT_NE(lastUrdfWarnings()[0].find("foot.urdf: link 'foot' <inertial>: mass 0 with a non-zero inertia"),
            std::string::npos)
      << lastUrdfWarnings()[0];
  const RobotModel without = loadUrdfString(armWith("", goodPole()), "pole.urdf");
  EXPECT_EQ(with.bodies[1].mass, without.bodies[1].mass);
  EXPECT_EQ((with.bodies[1].inertia - without.bodies[1].inertia).cwiseAbs().maxCoeff(), 0.0);
}

TEST(UrdfLoader, MasslessMovingLinkIsLocked) {
  const RobotModel model = loadUrdfString(armWith("", ""), "massless.urdf");
  EXPECT_EQ(model.nj, 0);
  ASSERT_FALSE(lastUrdfWarnings().empty());
  EXPECT_NE(lastUrdfWarnings().back().find("massless.urdf: joint 'shoulder' moves only links without mass"),
            std::string::npos)
      << lastUrdfWarnings().back();
}

TEST(UrdfLoader, BadJointsNameTheJoint) {
  std::string xml = armWith("", goodPole());
  const std::string zero_axis =
      std::string(xml).replace(xml.find("<axis xyz=\"0 1 0\"/>"), 19, "<axis xyz=\"0 0 0\"/>");
  std::string msg = test::messageOf<ModelError>([&] { loadUrdfString(zero_axis, "axis.urdf"); });
  EXPECT_NE(msg.find("axis.urdf: joint 'shoulder' <axis xyz>"), std::string::npos) << msg;
  const std::string floating =
      std::string(xml).replace(xml.find("type=\"revolute\""), 15, "type=\"floating\"");
  msg = test::messageOf<ModelError>([&] { loadUrdfString(floating, "floating.urdf"); });
  EXPECT_NE(msg.find("floating.urdf: joint 'shoulder'"), std::string::npos) << msg;
  const std::string no_child =
      "<robot name=\"r\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\"><parent "
      "link=\"a\"/><child link=\"ghost\"/></joint></robot>";
  msg = test::messageOf<ModelError>([&] { loadUrdfString(no_child, "ghost.urdf"); });
  EXPECT_NE(msg.find("ghost.urdf: joint 'j' <child link=\"ghost\">: no such link"), std::string::npos) << msg;
}

TEST(UrdfLoader, ShippedQuadrupedLayout) {
  const RobotModel model = loadUrdf(test::robotPath("quadruped"));
  EXPECT_EQ(model.nq, 19);
  EXPECT_EQ(model.nv, 18);
  EXPECT_EQ(model.nj, 12);
  EXPECT_EQ(model.bodies.size(), 13u);  // rotors and feet merged
  for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"})
    EXPECT_TRUE(model.frames[model.frameId(f)].leaf);
  const VecX effort = model.effortLimits();
  EXPECT_DOUBLE_EQ(effort.maxCoeff(), 44.0);
  EXPECT_DOUBLE_EQ(model.lowerLimits()[model.jointIndex("FL_calf_joint")], -2.775);
}

namespace {

/// A chain of `links` links joined by joints of `type` below a base with mass.
std::string chain(int links, const char* type) {
  std::string xml = std::string("<robot name=\"chain\"><link name=\"l0\"><inertial><mass value=\"1\"/>") +
                    kInertia + "</inertial></link>";
  for (int i = 1; i < links; ++i) {
    const std::string a = "l" + std::to_string(i - 1), b = "l" + std::to_string(i);
    xml += "<link name=\"" + b + "\"><inertial><mass value=\"0.1\"/>" + kInertia + "</inertial></link>";
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"" + type + "\"><parent link=\"" + a +
           "\"/><child link=\"" + b + "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/></joint>";
  }
  return xml + "</robot>";
}

}  // namespace

// Input depth never becomes recursion depth: a long chain loads (iteratively) up to the
// tree-depth bound and is refused beyond it, as is XML nested deeper than a URDF needs.
TEST(UrdfLoader, LongChainsAndDeepXmlAreBoundedNotRecursive) {
  const RobotModel model = loadUrdfString(chain(1000, "fixed"), "long.urdf");
  EXPECT_EQ(model.frames.size(), 1000u);
  EXPECT_EQ(model.bodies.size(), 1u);
  std::string msg =
      test::messageOf<ModelError>([&] { loadUrdfString(chain(20000, "fixed"), "deep_chain.urdf"); });
  EXPECT_NE(msg.find("deep_chain.urdf: link 'l1001' is 1001 links below its root (at most 1000"),
            std::string::npos)
      << msg;
  std::string nested = "<robot name=\"r\"><link name=\"a\">";
  for (int i = 0; i < 100000; ++i) nested += "<visual>";
  msg = test::messageOf<ModelError>([&] { loadUrdfString(nested, "nested.urdf"); });
  EXPECT_NE(msg.find("nested.urdf:1: XML elements nested more than 64 deep"), std::string::npos) << msg;
  msg = test::messageOf<ModelError>([&] { loadUrdfString(chain(1200, "revolute"), "many_joints.urdf"); });
  EXPECT_NE(msg.find("many_joints.urdf: link 'l1001' is 1001 links below"), std::string::npos) << msg;
}

// Values urdfdom would drop, demote or misread are errors naming the element.
TEST(UrdfLoader, BadNumbersNameTheElementAndTheAttribute) {
  const std::string good = armWith("", goodPole());
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"<mass value=\"1\"/>", "<mass value=\"inf\"/>",
       "link 'pole' <inertial> <mass value=\"inf\">: inf is out of range (expected a finite number in [0, "
       "1e+06] kg)"},
      {"<mass value=\"1\"/>", "<mass value=\"heavy\"/>",
       "link 'pole' <inertial> <mass value=\"heavy\">: not a number"},
      {"<mass value=\"1\"/>", "<mass value=\"1 2\"/>",
       "link 'pole' <inertial> <mass value=\"1 2\">: 2 numbers"},
      {"ixx=\"0.01\"", "ixx=\"nan\"", "link 'pole' <inertial> <inertia ixx=\"nan\">"},
      {"ixx=\"0.01\"", "", "link 'pole' <inertial> <inertia ixx>: missing"},
      {"<origin xyz=\"0 0 -0.5\"/>", "<origin xyz=\"0 0 1e308\"/>",
       "link 'pole' <inertial> <origin xyz=\"0 0 1e308\">: 1e+308 is out of range"},
      {"<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1\"/>", "joint 'shoulder' <axis xyz=\"0 1\">: 2 numbers"},
      {"lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\"",
       "joint 'shoulder' <limit>: lower 1 > upper -1 (expected lower <= upper)"},
      {"effort=\"5\"", "effort=\"-5\"", "joint 'shoulder' <limit effort=\"-5\">: -5 is out of range"},
      {"<parent link=\"world\"/>", "<parent link=\"wrold\"/>",
       "joint 'shoulder' <parent link=\"wrold\">: no such link in the file (closest: 'world'"},
  };
  for (const auto& c : cases) {
    std::string xml = good;
    ASSERT_NE(xml.find(c.from), std::string::npos) << c.from;
    xml.replace(xml.find(c.from), c.from.size(), c.to);
    const std::string msg = test::messageOf<ModelError>([&] { loadUrdfString(xml, "bad.urdf"); });
    EXPECT_NE(msg.find("bad.urdf: " + c.expect), std::string::npos) << c.to << ": " << msg;
  }
}

TEST(UrdfLoader, CyclesTwoParentsAndDuplicatesAreErrors) {
  const std::string links = "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>";
  auto joint = [](const char* name, const char* parent, const char* child) {
    return std::string("<joint name=\"") + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>";
  };
  std::string msg = test::messageOf<ModelError>([&] {
    loadUrdfString("<robot name=\"r\">" + links + joint("ab", "a", "b") + joint("bc", "b", "c") +
                       joint("ca", "c", "a") + "</robot>",
                   "cycle.urdf");
  });
  EXPECT_NE(msg.find("cycle.urdf: the joints "), std::string::npos) << msg;
  EXPECT_NE(msg.find("form a cycle"), std::string::npos) << msg;
  msg = test::messageOf<ModelError>([&] {
    loadUrdfString("<robot name=\"r\">" + links + joint("ab", "a", "b") + joint("cb", "c", "b") + "</robot>",
                   "two_parents.urdf");
  });
  EXPECT_NE(msg.find("two_parents.urdf: link 'b' is the child of joints 'ab' and 'cb'"), std::string::npos)
      << msg;
  msg = test::messageOf<ModelError>(
      [&] { loadUrdfString("<robot name=\"r\">" + links + "<link name=\"a\"/></robot>", "dup.urdf"); });
  EXPECT_NE(msg.find("dup.urdf:1: link 'a' is defined twice"), std::string::npos) << msg;
}

TEST(UrdfLoader, DirectoriesDevicesAndHugeFilesAreRefusedBeforeReading) {
  std::string msg = test::messageOf<ModelError>([] { loadUrdf(DWMPC_CONFIG_DIR); });
  EXPECT_NE(msg.find(": is a directory (expected a URDF file)"), std::string::npos) << msg;
  msg = test::messageOf<ModelError>([] { loadUrdf("/dev/zero"); });
  EXPECT_NE(msg.find("/dev/zero: not a regular file"), std::string::npos) << msg;
  const std::string path = test::writeTemp("huge.urdf", "");
  std::filesystem::resize_file(path, (64u << 20) + 1);  // sparse: nothing written
  msg = test::messageOf<ModelError>([&] { loadUrdf(path); });
  EXPECT_NE(msg.find("huge.urdf: 67108865 bytes (a URDF file is at most 64 MiB)"), std::string::npos) << msg;
  std::filesystem::remove(path);
}
