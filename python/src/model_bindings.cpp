// RobotModel in Python: loading from URDF, dimensions, names and limits, and the
// rigid-body algorithms (inverse and forward dynamics, mass matrix, kinematics, the Euler
// step with its derivatives) on NumPy arrays.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/algorithms/forward_dynamics.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <map>

#include "bindings.hpp"

namespace py = pybind11;

namespace dwmpc::python {

void checkSize(const Eigen::Ref<const VecX>& x, Eigen::Index expected, const char* name, const char* what) {
  if (x.size() == expected) return;
  throw py::value_error(std::string(name) + ": expected " + std::to_string(expected) + " entries (" + what +
                        "), got " + std::to_string(x.size()));
}

namespace {

BaseChoice baseChoice(const std::string& base) {
  if (base == "auto") return BaseChoice::Auto;
  if (base == "floating") return BaseChoice::Floating;
  if (base == "fixed") return BaseChoice::Fixed;
  throw py::value_error("base: expected \"auto\", \"floating\" or \"fixed\", got \"" + base + "\"");
}

std::vector<int> frameIds(const RobotModel& model, const std::vector<std::string>& frames) {
  std::vector<int> ids;
  for (const auto& f : frames) ids.push_back(model.frameId(f));  // ModelError naming the frame
  return ids;
}

/// The contact forces for the named frames: 3 per frame, zero when not given.
VecX contactForces(const std::optional<VecX>& forces, std::size_t frames) {
  const auto n = static_cast<Eigen::Index>(3 * frames);
  if (!forces) return VecX::Zero(n);
  checkSize(*forces, n, "forces", "3 per contact frame, world frame");
  return *forces;
}

Eigen::Matrix4d homogeneous(const Transform& T) {
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  H.topLeftCorner<3, 3>() = T.R;
  H.topRightCorner<3, 1>() = T.p;
  return H;
}

void checkState(const RobotModel& m, const VecX& q, const VecX* v) {
  checkSize(q, m.nq, "q", "configuration: base position, quaternion w x y z, joints");
  if (v) checkSize(*v, m.nv, "v", "velocity: base linear (world), angular (base), joint rates");
}

/// The semi-implicit Euler step of the whole body with its tangent-space Jacobians.
py::dict eulerStep(Robot& r, const VecX& q, const VecX& v, const VecX& tau, const std::optional<VecX>& forces,
                   double dt, const std::vector<std::string>& contacts, bool derivatives) {
  const RobotModel& m = *r.model;
  checkState(m, q, &v);
  checkSize(tau, m.nj, "tau", "one torque per moving joint");
  if (!(dt > 0.0))
    throw py::value_error("dt: expected a positive step in seconds, got " + std::to_string(dt));
  EulerStep step(m, frameIds(m, contacts));
  const VecX lambda = contactForces(forces, contacts.size());
  if (!step.compute(r.data, q, v, tau, lambda, VecX(), dt, derivatives))
    throw std::runtime_error(
        "step: undefined at this state (mass matrix not positive definite or "
        "accelerations not finite)");
  py::dict out;
  out["q_next"] = step.qNext();
  out["v_next"] = step.vNext();
  out["a"] = step.acceleration();
  if (derivatives) {
    out["Fx"] = step.Fx();
    out["Fu"] = step.Fu();
  }
  return out;
}

}  // namespace

void bindModel(py::module_& m) {
  py::class_<Robot, std::shared_ptr<Robot>>(m, "RobotModel",
                                            R"(A robot's kinematic tree after fixed joints were merged.

Coordinates follow MuJoCo's free joint: q = (base position, base quaternion w x y z,
joints), v = (base linear velocity in world, angular velocity in the base frame, joint
rates). A floating base has nq = nv + 1.)")
      .def_static(
          "from_urdf",
          [](const std::string& path, const std::string& root, const std::vector<std::string>& joints,
             const std::string& base, const std::map<std::string, double>& locked, bool balance_inertia) {
            UrdfOptions o;
            o.root_link = root;
            o.keep_joints = joints;
            o.base = baseChoice(base);
            o.locked_positions = locked;
            o.balance_inertia = balance_inertia;
            return std::make_shared<Robot>(std::make_shared<const RobotModel>(loadUrdf(path, o)));
          },
          py::arg("path"), py::arg("root") = "", py::arg("joints") = std::vector<std::string>{},
          py::arg("base") = "auto", py::arg("locked") = std::map<std::string, double>{},
          py::arg("balance_inertia") = true,
          R"(Loads a URDF. root: the link to use as the root (default: the URDF's); joints: the
moving joints to keep (default: all; the others are locked at `locked[name]`, default 0);
base: "auto" (fixed when the root link is "world"), "floating" or "fixed". Raises
ModelError naming the file and the element.)")
      .def_property_readonly("name", [](const Robot& r) { return r.model->name; })
      .def_property_readonly("source", [](const Robot& r) { return r.model->source; })
      .def_property_readonly("nq", [](const Robot& r) { return r.model->nq; })
      .def_property_readonly("nv", [](const Robot& r) { return r.model->nv; })
      .def_property_readonly(
          "nj", [](const Robot& r) { return r.model->nj; }, "moving (actuated) joints")
      .def_property_readonly("floating_base",
                             [](const Robot& r) { return r.model->base == BaseType::Floating; })
      .def_property_readonly("joint_names", [](const Robot& r) { return r.model->jointNames(); })
      .def_property_readonly("frame_names", [](const Robot& r) { return r.model->frameNames(); })
      .def_property_readonly("lower_limits", [](const Robot& r) { return r.model->lowerLimits(); })
      .def_property_readonly("upper_limits", [](const Robot& r) { return r.model->upperLimits(); })
      .def_property_readonly("effort_limits", [](const Robot& r) { return r.model->effortLimits(); })
      .def_property_readonly("velocity_limits", [](const Robot& r) { return r.model->velocityLimits(); })
      .def_property_readonly("total_mass", [](const Robot& r) { return r.model->totalMass(); })
      .def_property_readonly("gravity", [](const Robot& r) { return VecX(r.model->gravity); })
      .def(
          "joint_index", [](const Robot& r, const std::string& name) { return r.model->jointIndex(name); },
          py::arg("name"), "0..nj-1; raises ModelError for an unknown joint")
      .def(
          "neutral", [](const Robot& r) { return r.model->neutral(); },
          "zero joints, identity base orientation, base at the origin")
      .def(
          "integrate",
          [](const Robot& r, const VecX& q, const VecX& v) {
            checkState(*r.model, q, &v);
            return r.model->integrate(q, v);
          },
          py::arg("q"), py::arg("v"), "q (+) v on the configuration manifold")
      .def(
          "difference",
          [](const Robot& r, const VecX& q0, const VecX& q1) {
            checkState(*r.model, q0, nullptr);
            checkSize(q1, r.model->nq, "q1", "configuration");
            return r.model->difference(q0, q1);
          },
          py::arg("q0"), py::arg("q1"), "the tangent vector d with q0 (+) d = q1")
      .def(
          "random_configuration",
          [](const Robot& r, unsigned seed) {
            std::mt19937 rng(seed);
            return r.model->randomConfiguration(rng);
          },
          py::arg("seed") = 1, "joints uniform within their limits, a random unit quaternion")
      .def(
          "rnea",
          [](Robot& r, const VecX& q, const VecX& v, const VecX& a, const std::vector<std::string>& contacts,
             const std::optional<VecX>& forces) {
            checkState(*r.model, q, &v);
            checkSize(a, r.model->nv, "a", "acceleration");
            return VecX(rnea(*r.model, r.data, q, v, a, frameIds(*r.model, contacts),
                             contactForces(forces, contacts.size())));
          },
          py::arg("q"), py::arg("v"), py::arg("a"), py::arg("contacts") = std::vector<std::string>{},
          py::arg("forces") = py::none(),
          "inverse dynamics: M(q) a + b(q, v) - Jc(q)^T forces (nv); forces: 3 per contact frame, world "
          "frame")
      .def(
          "bias",
          [](Robot& r, const VecX& q, const VecX& v) {
            checkState(*r.model, q, &v);
            return VecX(bias(*r.model, r.data, q, v));
          },
          py::arg("q"), py::arg("v"), "b(q, v): Coriolis, centrifugal and gravity forces")
      .def(
          "crba",
          [](Robot& r, const VecX& q) {
            checkState(*r.model, q, nullptr);
            return MatX(crba(*r.model, r.data, q));
          },
          py::arg("q"), "the joint-space inertia matrix M(q), nv x nv")
      .def(
          "forward_dynamics",
          [](Robot& r, const VecX& q, const VecX& v, const VecX& tau,
             const std::vector<std::string>& contacts, const std::optional<VecX>& forces) {
            checkState(*r.model, q, &v);
            checkSize(tau, r.model->nj, "tau", "one torque per moving joint");
            return VecX(forwardDynamics(*r.model, r.data, q, v, tau, frameIds(*r.model, contacts),
                                        contactForces(forces, contacts.size())));
          },
          py::arg("q"), py::arg("v"), py::arg("tau"), py::arg("contacts") = std::vector<std::string>{},
          py::arg("forces") = py::none(), "a = M^-1 (S tau + Jc^T forces - b), nv")
      .def(
          "frame_placement",
          [](Robot& r, const VecX& q, const std::string& frame) {
            checkState(*r.model, q, nullptr);
            const int id = r.model->frameId(frame);
            forwardKinematics(*r.model, r.data, q);
            return homogeneous(framePlacement(*r.model, r.data, id));
          },
          py::arg("q"), py::arg("frame"), "the frame's world pose as a 4 x 4 homogeneous matrix")
      .def(
          "frame_jacobian",
          [](Robot& r, const VecX& q, const std::string& frame) {
            checkState(*r.model, q, nullptr);
            const int id = r.model->frameId(frame);
            forwardKinematics(*r.model, r.data, q);
            MatX J(6, r.model->nv);
            frameJacobian(*r.model, r.data, id, J);
            return J;
          },
          py::arg("q"), py::arg("frame"),
          "6 x nv: the frame origin's linear velocity, then its angular velocity, both in world axes")
      .def(
          "center_of_mass",
          [](Robot& r, const VecX& q) {
            checkState(*r.model, q, nullptr);
            const CenterOfMass c = centerOfMass(*r.model, r.data, q);
            return VecX(c.position);
          },
          py::arg("q"), "the centre of mass in world coordinates")
      .def("step", &eulerStep, py::arg("q"), py::arg("v"), py::arg("tau"), py::arg("forces") = py::none(),
           py::arg("dt") = 0.01, py::arg("contacts") = std::vector<std::string>{},
           py::arg("derivatives") = true,
           R"(The semi-implicit Euler step v+ = v + dt a, q+ = q (+) dt v+ under point contact forces.

Returns a dict: q_next, v_next, a and, with derivatives, Fx = d(dq+, v+)/d(dq, v) and
Fu = d(dq+, v+)/d(tau, forces) in the tangent space.)")
      .def("__repr__", [](const Robot& r) {
        return "<dwmpc.RobotModel '" + r.model->name + "': nq " + std::to_string(r.model->nq) + ", nv " +
               std::to_string(r.model->nv) + ", " + std::to_string(r.model->frames.size()) + " frames>";
      });
}

}  // namespace dwmpc::python
