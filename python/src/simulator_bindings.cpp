// The MuJoCo simulator in Python: the robot's state and torques in dwmpc's order, a push
// at the trunk, physics steps; and `check_model`, our dynamics against MuJoCo's.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <dwmpc/mujoco/model_check.hpp>
#include <dwmpc/mujoco/renderer.hpp>
#include <dwmpc/mujoco/simulator.hpp>

#include "bindings.hpp"

namespace py = pybind11;

namespace dwmpc::python {

namespace {

/// Headless pictures of one simulator; holds the Python object so the simulator outlives it.
struct Render {
  Render(py::object owner, int width, int height, const CameraView& view)
      : sim_object(std::move(owner)), sim(sim_object.cast<Sim&>()), renderer(sim.sim, width, height, view) {}
  py::object sim_object;
  Sim& sim;
  OffscreenRenderer renderer;
};

py::dict checkResult(const ModelCheckResult& r) {
  py::dict d;
  d["samples"] = r.samples;
  d["mass_matrix"] = r.mass_matrix;
  d["bias"] = r.bias;
  d["jacobian"] = r.jacobian;
  d["kinematics"] = r.kinematics;
  d["step_dx"] = r.step_dx;
  d["step_du"] = r.step_du;
  d["dynamics_bound"] = r.dynamics_bound;
  d["derivative_bound"] = r.derivative_bound;
  d["contact_frames"] = r.contact_frames;
  d["passed"] = r.passed();
  return d;
}

}  // namespace

void bindSimulator(py::module_& m) {
  py::class_<Sim>(m, "Simulator",
                  R"(MuJoCo 2.2 physics of a robot from its MJCF (as `dwmpc model mjcf` writes it).

Simulator(model, mjcf, feet): joints are matched by name; feet names the foot links
whose contacts foot_contacts() reports. Raises ModelError naming the file.)")
      .def(py::init<std::shared_ptr<Robot>, const std::string&, const std::vector<std::string>&>(),
           py::arg("model"), py::arg("mjcf"), py::arg("feet") = std::vector<std::string>{})
      .def_property_readonly("timestep", [](const Sim& s) { return s.sim.timestep(); })
      .def_property_readonly("time", [](const Sim& s) { return s.sim.time(); })
      .def(
          "set_state",
          [](Sim& s, const VecX& q, const VecX& v) {
            checkSize(q, s.robot->model->nq, "q", "configuration");
            checkSize(v, s.robot->model->nv, "v", "velocity");
            s.sim.setState(q, v);
          },
          py::arg("q"), py::arg("v"))
      .def(
          "state",
          [](const Sim& s) {
            VecX q, v;
            s.sim.state(q, v);
            return py::make_tuple(q, v);
          },
          "(q, v) in dwmpc's order")
      .def(
          "set_joint_torques",
          [](Sim& s, const VecX& tau) {
            checkSize(tau, s.robot->model->nj, "tau", "one torque per moving joint");
            s.sim.setJointTorques(tau);
          },
          py::arg("tau"), "held until changed; MuJoCo clamps them to the motors' ranges")
      .def(
          "applied_joint_torques", [](const Sim& s) { return s.sim.appliedJointTorques(); },
          "the torques MuJoCo applied in the last step, after clamping")
      .def(
          "torque_range",
          [](const Sim& s) {
            VecX lower, upper;
            s.sim.torqueRange(lower, upper);
            return py::make_tuple(lower, upper);
          },
          "(lower, upper) per joint; +-inf where the MJCF leaves a motor unlimited")
      .def(
          "mass_matrix", [](const Sim& s) { return s.sim.massMatrix(); },
          "MuJoCo's joint-space inertia at the current state, dwmpc order, armature included")
      .def(
          "set_trunk_force", [](Sim& s, const Vec3& f) { s.sim.setTrunkForce(f); }, py::arg("force"),
          "a world-frame force [N] at the trunk's centre of mass, until changed")
      .def(
          "step",
          [](Sim& s, int steps) {
            if (steps < 1) throw py::value_error("steps: expected at least 1, got " + std::to_string(steps));
            for (int i = 0; i < steps; ++i) s.sim.step();
            return s.sim.divergence();
          },
          py::arg("steps") = 1,
          "advances the physics; returns why MuJoCo diverged, or an empty string while it is sound")
      .def(
          "foot_contacts", [](const Sim& s) { return s.sim.footContacts(); }, "per foot: touching the floor");

  py::class_<Render>(m, "Renderer", R"(Headless pictures of a Simulator (EGL, no display needed).

Renderer(simulator, width=640, height=480, distance=1.6, azimuth=135, elevation=-20): a
camera that follows the trunk at distance [m], azimuth and elevation [deg]. Raises
RuntimeError naming what failed when no off-screen OpenGL context can be made.)")
      .def(py::init(
               [](py::object sim, int width, int height, double distance, double azimuth, double elevation) {
                 sim.cast<Sim&>();  // a TypeError for anything but a Simulator
                 if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
                   throw py::value_error("width, height: expected 1..8192 pixels, got " +
                                         std::to_string(width) + " x " + std::to_string(height));
                 return std::make_unique<Render>(std::move(sim), width, height,
                                                 CameraView{distance, azimuth, elevation});
               }),
           py::arg("simulator"), py::arg("width") = 640, py::arg("height") = 480, py::arg("distance") = 1.6,
           py::arg("azimuth") = 135.0, py::arg("elevation") = -20.0)
      .def(
          "render",
          [](Render& r) {
            r.renderer.render(r.sim.sim);
            py::array_t<unsigned char> image({r.renderer.height(), r.renderer.width(), 3});
            std::copy(r.renderer.rgb().begin(), r.renderer.rgb().end(), image.mutable_data());
            return image;
          },
          "The simulator's current state as an (height, width, 3) uint8 RGB array, top row first.")
      .def(
          "save_png", [](const Render& r, const std::string& path) { r.renderer.savePng(path); },
          py::arg("path"),
          "Writes the last render as a PNG; raises RuntimeError naming the file on failure.");

  m.def(
      "check_model",
      [](const std::string& urdf, int samples, unsigned seed) {
        if (samples < 1)
          throw py::value_error("samples: expected at least 1, got " + std::to_string(samples));
        ModelCheckOptions o;
        o.samples = samples;
        o.seed = seed;
        return checkResult(checkModel(urdf, UrdfOptions{}, o));
      },
      py::arg("urdf"), py::arg("samples") = 100, py::arg("seed") = 1,
      R"(`dwmpc model check`: the mass matrix, bias forces, Jacobians and placements against
MuJoCo's, and the step derivatives against finite differences, at random states. Returns
the worst relative errors and whether they pass the bounds.)");
}

}  // namespace dwmpc::python
