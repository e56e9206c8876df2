// `dwmpc robot init`: what it finds in a URDF (limbs, feet, contact spheres, a standing
// pose) and the files it writes, checked against the shipped configs and public robots.
#include <gtest/gtest.h>

#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/model/mesh_vertices.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "robot_init/init_plan.hpp"
#include "test_helpers.hpp"

namespace dwmpc {
namespace {

namespace fs = std::filesystem;
using app::InitPlanResult;
using app::planRobotInit;

std::string referenceRobot(const std::string& file) {
  return std::string(DWMPC_CONFIG_DIR) + "/../../shared/reference/robots/" + file;
}

app::InitRequest request(const std::string& urdf, const std::string& srdf = "", const std::string& pose = "",
                         const std::vector<std::string>& feet = {}) {
  app::InitRequest r;
  r.urdf = urdf;
  r.srdf = srdf;
  r.pose = pose;
  r.feet = feet;
  return r;
}

/// Writes the init files into a fresh folder and returns it.
fs::path writeInit(InitPlanResult& r, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dwmpc_test_init_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  r.plan.urdf = fs::weakly_canonical(r.plan.urdf_source).string();
  for (const auto& [file, text] : app::initFiles(r.plan)) std::ofstream(dir / file) << text;
  return dir;
}

std::set<std::set<std::string>> subsystemJointSets(const std::string& split_file, const RobotModel& model,
                                                   const std::vector<std::string>& contacts) {
  SplitConfig split = loadSplitConfig(split_file);
  resolveSplit(split, model, contacts);
  std::set<std::set<std::string>> sets;
  const auto names = model.jointNames();
  for (const auto& s : split.subsystems) {
    std::set<std::string> joints;
    for (int j : s.joint_indices) joints.insert(names[j]);
    sets.insert(joints);
  }
  return sets;
}

TEST(RobotInit, ShippedQuadrupedGivesTheShippedConfigs) {
  const std::string urdf = test::robotPath("quadruped");
  InitPlanResult r =
      planRobotInit(request(urdf, std::string(DWMPC_CONFIG_DIR) + "/robots/quadruped.srdf", "", {}));
  const auto legs = r.plan.anatomy.legs();
  ASSERT_EQ(legs.size(), 4u);
  const std::vector<std::string> roles = {"FL", "FR", "HL", "HR"},
                                 feet = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(legs[i]->role, roles[i]);
    EXPECT_EQ(legs[i]->foot, feet[i]);
    EXPECT_FALSE(legs[i]->sphere.guessed);
    EXPECT_DOUBLE_EQ(legs[i]->sphere.radius, 0.0265);
  }
  EXPECT_TRUE(r.guessed.empty()) << r.guessed.front();
  const fs::path dir = writeInit(r, "quadruped");
  const ProblemConfig mine = loadProblemConfig((dir / "trot.toml").string());
  const ProblemConfig shipped =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_trot_mpc.toml");
  EXPECT_EQ(mine.contacts, shipped.contacts);
  EXPECT_NEAR(mine.ground_height, shipped.ground_height, 1e-12);
  const BuiltProblem a = buildProblem(mine), b = buildProblem(shipped);
  EXPECT_LT((a.ocp->initialConfiguration() - b.ocp->initialConfiguration()).norm(), 1e-9)
      << "the same standing state";
  EXPECT_EQ(subsystemJointSets((dir / "split_front_back.toml").string(), *a.model, mine.contacts),
            subsystemJointSets(std::string(DWMPC_CONFIG_DIR) + "/splits/quadruped_front_back.toml", *a.model,
                               mine.contacts));
  EXPECT_EQ(subsystemJointSets((dir / "split_per_limb.toml").string(), *a.model, mine.contacts).size(), 4u);
  EXPECT_NO_THROW(loadScenarioConfig((dir / "trot_push.toml").string()));
}

TEST(RobotInit, ShippedManipulatorGivesTheThreeWaySplit) {
  const std::string urdf = test::robotPath("quadruped_arm");
  InitPlanResult r =
      planRobotInit(request(urdf, std::string(DWMPC_CONFIG_DIR) + "/robots/quadruped_arm.srdf", "", {}));
  ASSERT_EQ(r.plan.anatomy.legs().size(), 4u);
  ASSERT_EQ(r.plan.anatomy.limbs.size(), 5u);
  EXPECT_EQ(r.plan.anatomy.limbs.back().name, "arm");
  EXPECT_FALSE(r.plan.anatomy.limbs.back().leg);
  const fs::path dir = writeInit(r, "quadruped_arm");
  const ProblemConfig mine = loadProblemConfig((dir / "trot.toml").string());
  const BuiltProblem a = buildProblem(mine);
  EXPECT_EQ(subsystemJointSets((dir / "split_three_way.toml").string(), *a.model, mine.contacts),
            subsystemJointSets(std::string(DWMPC_CONFIG_DIR) + "/splits/quadruped_arm_three.toml", *a.model,
                               mine.contacts));
  const SplitConfig three = loadSplitConfig((dir / "split_three_way.toml").string());
  for (const auto& s : three.subsystems) EXPECT_EQ(s.owns_base, s.name != "arm") << s.name;
}

TEST(RobotInit, WithoutSrdfOrCollisionItSaysWhatItGuessed) {
  // The shipped quadruped with its collision spheres taken out.
  std::ifstream in(test::robotPath("quadruped"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at; (at = text.find("<collision>")) != std::string::npos;)
    text.erase(at, text.find("</collision>", at) + std::string("</collision>").size() - at);
  const std::string urdf = test::writeTemp("no_collision.urdf", text);
  InitPlanResult r = planRobotInit(request(urdf, "", "", {}));
  const auto legs = r.plan.anatomy.legs();
  ASSERT_EQ(legs.size(), 4u);
  for (const auto* l : legs) EXPECT_TRUE(l->sphere.guessed);
  std::string all;
  for (const auto& g : r.guessed) all += g + "\n";
  EXPECT_NE(all.find("foot FL_foot: no collision shape: radius guessed"), std::string::npos) << all;
  EXPECT_NE(all.find("standing pose: computed"), std::string::npos) << all;
  // The computed stance: every foot under its hip (as it hangs at zero), within the limits.
  const RobotModel& model = *r.model;
  VecX q = app::clampedNeutral(model), hanging = q;
  q.tail(model.nj) = r.plan.pose.joints;
  RobotData d0(model), d1(model);
  forwardKinematics(model, d0, hanging);
  forwardKinematics(model, d1, q);
  for (const auto* l : legs) {
    const Vec3 p0 = framePlacement(model, d0, model.frameId(l->foot)).p;
    const Vec3 p1 = framePlacement(model, d1, model.frameId(l->foot)).p;
    EXPECT_NEAR(p1.x(), p0.x(), 1e-4) << l->foot;
    EXPECT_NEAR(p1.y(), p0.y(), 1e-4) << l->foot;
    EXPECT_LT(p1.z(), 0.0);
  }
  for (int j = 0; j < model.nj; ++j) {
    const Body& b = app::jointBody(model, j);
    EXPECT_GE(r.plan.pose.joints[j], b.lower);
    EXPECT_LE(r.plan.pose.joints[j], b.upper);
  }
  // And the problem it writes stands the robot on those guessed spheres.
  const fs::path dir = writeInit(r, "no_collision");
  EXPECT_NO_THROW(buildProblem(loadProblemConfig((dir / "trot.toml").string())));
}

TEST(RobotInit, PublicQuadrupedsFeetAndOffsets) {
  struct Case {
    const char* urdf;
    std::vector<std::string> feet;
    double radius, centre_z;
  };
  for (const Case& c : {Case{"a1", {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}, 0.02, 0.0},
                        Case{"b1", {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}, 0.04, 0.0},
                        Case{"anymal_c", {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}, 0.03, 0.0225}}) {
    const std::string urdf = referenceRobot(std::string(c.urdf) + ".urdf");
    if (!fs::exists(urdf)) GTEST_SKIP() << "no ../shared/reference/robots beside the checkout";
    InitPlanResult r = planRobotInit(request(urdf, referenceRobot(std::string(c.urdf) + ".srdf"), "", {}));
    const auto legs = r.plan.anatomy.legs();
    ASSERT_EQ(legs.size(), 4u) << c.urdf;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(legs[i]->foot, c.feet[i]) << c.urdf;
      EXPECT_DOUBLE_EQ(legs[i]->sphere.radius, c.radius) << c.urdf;
      EXPECT_NEAR(legs[i]->sphere.centre.z(), c.centre_z, 1e-12) << c.urdf;
    }
    // The sphere keeps its offset in the MJCF.
    const auto files = app::initFiles(r.plan);
    const std::string& mjcf = files.at(r.model->name + ".xml");
    const std::string geom = "<geom name=\"" + c.feet[0] + "\" type=\"sphere\" pos=\"0 0 ";
    ASSERT_NE(mjcf.find(geom), std::string::npos) << c.urdf;
    EXPECT_NEAR(std::stod(mjcf.substr(mjcf.find(geom) + geom.size())), c.centre_z, 1e-12) << c.urdf;
  }
}

TEST(RobotInit, PointFootedBipedsAreToldWhatTheWrittenFilesCannotDo) {
  const std::string urdf = referenceRobot("bolt.urdf");
  if (!fs::exists(urdf)) GTEST_SKIP() << "no ../shared/reference/robots beside the checkout";
  InitPlanResult r = planRobotInit(request(urdf));
  ASSERT_EQ(r.plan.anatomy.legs().size(), 2u);
  ASSERT_EQ(app::unsupportedFor(r.plan).size(), 1u);
  EXPECT_NE(app::unsupportedFor(r.plan).front().find("2 legs on point feet"), std::string::npos);
  const std::string scenario = app::initFiles(r.plan).at("trot_push.toml");
  EXPECT_EQ(scenario.rfind("# NOT SUPPORTED YET: 2 legs on point feet", 0), 0u);
  const std::string a1 = referenceRobot("a1.urdf");
  InitPlanResult quadruped = planRobotInit(request(a1, referenceRobot("a1.srdf")));
  EXPECT_TRUE(app::unsupportedFor(quadruped.plan).empty());
  EXPECT_EQ(app::initFiles(quadruped.plan).at("trot_push.toml").find("NOT SUPPORTED"), std::string::npos);
}

// Talos's box feet (0.21 x 0.13 x 0.02 m, 0.1 m under the ankle link, whose welded sole link
// sits 0.107 m under it) become soles of four corner contacts on the floor when standing.
TEST(RobotInit, BoxFeetBecomeSolesOfFourCornerContactsOnTheFloor) {
  const std::string urdf = referenceRobot("talos_reduced_box.urdf");
  if (!fs::exists(urdf)) GTEST_SKIP() << "no ../shared/reference/robots beside the checkout";
  InitPlanResult r = planRobotInit(request(urdf, referenceRobot("talos.srdf")));
  const auto legs = r.plan.anatomy.legs();
  ASSERT_EQ(legs.size(), 2u);
  for (const app::Limb* leg : legs) {
    ASSERT_TRUE(leg->flat) << leg->foot;
    EXPECT_NEAR(leg->sole.length, 0.21, 1e-12);
    EXPECT_NEAR(leg->sole.width, 0.13, 1e-12);
    EXPECT_NEAR(leg->sole.centre.z(), 0.107 - 0.11, 1e-12) << leg->foot;
    EXPECT_NEAR(leg->sole_thickness, 0.02, 1e-12);
  }
  EXPECT_TRUE(app::unsupportedFor(r.plan).empty());
  const fs::path dir = writeInit(r, "talos");
  for (const char* motion : {"walk", "step", "balance"}) {
    ASSERT_TRUE(fs::exists(dir / (std::string(motion) + ".toml"))) << motion;
    const ScenarioConfig scenario = loadScenarioConfig((dir / (std::string(motion) + "_push.toml")).string());
    EXPECT_EQ(fs::path(scenario.problem).filename(), std::string(motion) + ".toml");
  }
  const ProblemConfig balance = loadProblemConfig((dir / "balance.toml").string());
  EXPECT_EQ(balance.gait.duty_factor, 1.0);
  EXPECT_EQ(balance.command.base_velocity, Vec3::Zero());
  EXPECT_EQ(loadProblemConfig((dir / "step.toml").string()).command.base_velocity, Vec3::Zero());
  const ProblemConfig config = loadProblemConfig((dir / "walk.toml").string());
  ASSERT_EQ(config.feet.size(), 2u);
  ASSERT_EQ(config.contacts.size(), 8u);
  EXPECT_EQ(config.contacts[0], config.feet[0] + ":front_left");
  EXPECT_EQ(config.gait.phase_offsets, (std::vector<double>{0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5}));
  const BuiltProblem built = buildProblem(config);
  const RobotModel& model = *built.model;
  RobotData data(model);
  forwardKinematics(model, data, built.ocp->initialConfiguration());
  for (std::size_t f = 0; f < 2; ++f) {
    const Transform foot = framePlacement(model, data, model.frameId(config.feet[f]));
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (std::size_t k = 4 * f; k < 4 * f + 4; ++k) {
      const Vec3 p = framePlacement(model, data, built.contacts[k]).p;
      // On the floor: the half-sitting ankle roll (-0.0017 rad) lifts a side by 0.22 mm.
      EXPECT_NEAR(p.z(), 0.0, 3e-4) << config.contacts[k];
      lo = lo.cwiseMin(foot.inverse().act(p));
      hi = hi.cwiseMax(foot.inverse().act(p));
    }
    EXPECT_NEAR(hi.x() - lo.x(), 0.21, 1e-9);
    EXPECT_NEAR(hi.y() - lo.y(), 0.13, 1e-9);
  }
  // The per-limb split names the feet; each leg's subsystem holds its sole's four corners.
  SplitConfig split = loadSplitConfig((dir / "split_per_limb.toml").string());
  resolveSplit(split, model, config.contacts);
  int with_contacts = 0;
  for (const auto& s : split.subsystems)
    if (!s.contact_indices.empty()) {
      ++with_contacts;
      EXPECT_EQ(s.contact_indices.size(), 4u) << s.name;
    }
  EXPECT_EQ(with_contacts, 2);
  // MuJoCo gets the soles as boxes under the feet.
  const std::string mjcf = app::initFiles(r.plan).at("talos.xml");
  EXPECT_NE(mjcf.find("<geom name=\"left_sole_link\" type=\"box\""), std::string::npos);
}

TEST(RobotInit, SrdfErrorsNameTheFileThePostureAndTheJoint) {
  const std::string urdf = test::robotPath("quadruped");
  const std::string bad_joint = test::writeTemp("bad_joint.srdf",
                                                "<robot name=\"q\"><group_state name=\"standing\" "
                                                "group=\"all\"><joint name=\"FL_hip_jiont\" value=\"0.1\"/>"
                                                "</group_state></robot>");
  try {
    planRobotInit(request(urdf, bad_joint, "", {}));
    FAIL() << "an unknown joint was accepted";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_joint.srdf"), std::string::npos) << m;
    EXPECT_NE(m.find("'FL_hip_jiont'"), std::string::npos) << m;
    EXPECT_NE(m.find("'FL_hip_joint'"), std::string::npos) << "the closest name: " << m;
  }
  const std::string outside = test::writeTemp("outside.srdf",
                                              "<robot name=\"q\"><group_state name=\"standing\" "
                                              "group=\"all\"><joint name=\"FL_calf_joint\" value=\"0.5\"/>"
                                              "</group_state></robot>");
  EXPECT_THROW(
      {
        try {
          planRobotInit(request(urdf, outside, "", {}));
        } catch (const ModelError& e) {
          EXPECT_NE(std::string(e.what()).find("outside its limits"), std::string::npos) << e.what();
          throw;
        }
      },
      ModelError);
  try {
    planRobotInit(request(urdf, std::string(DWMPC_CONFIG_DIR) + "/robots/quadruped.srdf", "crouch", {}));
    FAIL() << "a missing posture was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("the file has: 'standing'"), std::string::npos) << e.what();
  }
  try {
    planRobotInit(request(urdf, "", "", {"FL_fot"}));
    FAIL() << "an unknown foot was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'FL_foot'"), std::string::npos) << e.what();
  }
}

TEST(ContactSphere, LowestPointsOfBoxesAndCylinders) {
  // A box 0.2 x 0.1 x 0.04 centred 0.1 below the link: its bottom face at 0.12; the
  // sphere of its thinnest half width (0.02) touches there.
  CollisionShape box;
  box.kind = CollisionShape::Kind::Box;
  box.size = Vec3(0.1, 0.05, 0.02);
  box.origin.p = Vec3(0, 0, -0.1);
  const ContactSphere b = lowestContactSphere({box}, Mat3::Identity(), 0.01);
  EXPECT_FALSE(b.guessed);
  EXPECT_DOUBLE_EQ(b.radius, 0.02);
  EXPECT_NEAR(b.centre.z() - b.radius, -0.12, 1e-12);
  // A wheel: a cylinder of radius 0.05 with its axis along y, 0.3 below: lowest at 0.35.
  CollisionShape wheel;
  wheel.kind = CollisionShape::Kind::Cylinder;
  wheel.size = Vec3(0.05, 0.01, 0);
  wheel.origin.p = Vec3(0, 0, -0.3);
  wheel.origin.R = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  const ContactSphere w = lowestContactSphere({wheel, box}, Mat3::Identity(), 0.01);
  EXPECT_EQ(w.from, "cylinder");
  EXPECT_NEAR(w.centre.z(), -0.3, 1e-12);
  EXPECT_DOUBLE_EQ(w.radius, 0.05);
  // A link tilted by 90 degrees about x: the box's long side (0.2, along x) stays
  // horizontal, its 0.1 (y) side points down: the bottom at 0.05 below the centre.
  const Mat3 tilt = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  EXPECT_NEAR(depthBelowOrigin(box, tilt), 0.05, 1e-12);
  // Only a mesh: a stated guess.
  CollisionShape mesh;
  mesh.kind = CollisionShape::Kind::Mesh;
  const ContactSphere m = lowestContactSphere({mesh}, Mat3::Identity(), 0.01);
  EXPECT_TRUE(m.guessed);
  EXPECT_NE(m.from.find("mesh"), std::string::npos);
}

TEST(ContactSphere, MeshesFoundByPackageAndReadInEachFormat) {
  // A foot mesh: a 4 cm cube whose bottom face is 5 cm below the link, as STL (ASCII and
  // binary), OBJ and COLLADA, in a package laid out as <pkg>/urdf and <pkg>/meshes.
  const fs::path pkg = fs::temp_directory_path() / "dwmpc_test_meshes" / "foot_pkg";
  fs::remove_all(pkg.parent_path());
  fs::create_directories(pkg / "urdf");
  fs::create_directories(pkg / "meshes");
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(i & 1 ? 0.02 : -0.02, i & 2 ? 0.02 : -0.02, i & 4 ? -0.01 : -0.05);
  {
    std::ofstream stl(pkg / "meshes" / "foot.stl");
    stl << "solid foot\n";
    for (int t = 0; t + 2 < 8; ++t)
      stl << " facet normal 0 0 1\n  outer loop\n   vertex " << corners[t].transpose() << "\n   vertex "
          << corners[t + 1].transpose() << "\n   vertex " << corners[t + 2].transpose()
          << "\n  endloop\n endfacet\n";
    stl << "endsolid foot\n";
    std::ofstream bin(pkg / "meshes" / "foot_binary.stl", std::ios::binary);
    const std::string header(80, ' ');
    bin.write(header.data(), 80);
    const std::uint32_t n = 6;
    bin.write(reinterpret_cast<const char*>(&n), 4);
    for (int t = 0; t + 2 < 8; ++t) {
      float f[12] = {0, 0, 1};
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) f[3 + 3 * k + a] = static_cast<float>(corners[t + k][a]);
      bin.write(reinterpret_cast<const char*>(f), 48);
      bin.write("\0\0", 2);
    }
    std::ofstream obj(pkg / "meshes" / "foot.obj");
    for (const Vec3& c : corners) obj << "v " << c.transpose() << "\n";
    obj << "f 1 2 3\n";
    std::ofstream dae(pkg / "meshes" / "foot.dae");
    dae << "<COLLADA><library_geometries><geometry><mesh><source id=\"foot-positions\"><float_array "
           "count=\"24\">";
    for (const Vec3& c : corners) dae << c.transpose() << " ";
    dae << "</float_array></source></mesh></geometry></library_geometries></COLLADA>";
  }
  const std::string urdf = (pkg / "urdf" / "robot.urdf").string();
  std::ofstream(urdf) << "<robot name=\"r\"/>";
  for (const char* file : {"foot.stl", "foot_binary.stl", "foot.obj", "foot.dae"}) {
    const std::string path = resolveMeshPath(std::string("package://foot_pkg/meshes/") + file, urdf, {});
    ASSERT_EQ(path, (pkg / "meshes" / file).lexically_normal().string()) << file;
    CollisionShape mesh;
    mesh.kind = CollisionShape::Kind::Mesh;
    mesh.mesh_file = path;
    mesh.vertices = loadMeshVertices(path);
    ASSERT_EQ(mesh.vertices.size() >= 8, true) << file;
    const ContactSphere s = lowestContactSphere({mesh}, Mat3::Identity(), 0.01);
    EXPECT_FALSE(s.guessed) << file;
    EXPECT_NEAR(s.radius, 0.02, 1e-7) << file;  // half the cube's width
    EXPECT_NEAR(s.centre.z() - s.radius, -0.05, 1e-7) << file;
    EXPECT_NE(s.from.find(file), std::string::npos) << s.from;
  }
  // Found under a --package-path too; a missing one, and one of a format not read, are said.
  EXPECT_EQ(resolveMeshPath("package://foot_pkg/meshes/foot.obj", "/nowhere/robot.urdf",
                            {pkg.parent_path().string()}),
            (pkg / "meshes" / "foot.obj").lexically_normal().string());
  EXPECT_EQ(resolveMeshPath("package://foot_pkg/meshes/none.stl", urdf, {}), "");
  EXPECT_TRUE(loadMeshVertices((pkg / "urdf" / "robot.urdf").string()).empty());
  std::ofstream(pkg / "meshes" / "broken.obj") << "v 1 2\n";
  EXPECT_THROW(loadMeshVertices((pkg / "meshes" / "broken.obj").string()), ModelError);
}

}  // namespace
}  // namespace dwmpc
