#include <mujoco/mujoco.h>
#include <unistd.h>

#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/model/mjcf_writer.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/mujoco/model_check.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>

namespace dwmpc {

namespace {

double relativeError(const MatX& ours, const MatX& ref) {
  const double scale = ref.cwiseAbs().maxCoeff();
  return (ours - ref).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
}

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, MjModelDeleter> loadMujoco(const std::string& mjcf, const std::string& source) {
  const auto path =
      std::filesystem::temp_directory_path() / ("dwmpc_check_" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(path);
    out << mjcf;
  }
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  if (!m) throw ModelError(source + ": MuJoCo rejected the generated MJCF: " + error);
  return std::unique_ptr<mjModel, MjModelDeleter>(m);
}

}  // namespace

void stepDerivativesByDifferences(const RobotModel& model, RobotData& data, EulerStep& step, const VecX& q,
                                  const VecX& v, const VecX& tau, const VecX& lambda, double dt, MatX& Fx,
                                  MatX& Fu) {
  const int nv = model.nv;
  const VecX none;
  VecX qp, vp, qm, vm;
  // d(next state) along one direction, entry by entry as in Ridders' method: central
  // differences at step sizes from 0.1 down by halves, each pair combined (Richardson) so
  // that the h^2 error cancels, and of those estimates the one that agrees best with its
  // neighbours. One fixed step cannot serve every entry: where the next state is large
  // (light links on a long chain) round-off needs steps of 1e-2, where it is small
  // truncation needs 1e-4.
  auto column = [&](const std::function<void(double)>& at, Eigen::Ref<VecX> out) {
    auto central = [&](double h) {
      at(h);
      qp = step.qNext();
      vp = step.vNext();
      at(-h);
      qm = step.qNext();
      vm = step.vNext();
      VecX d(2 * nv);
      d << model.difference(qm, qp) / (2 * h), (vp - vm) / (2 * h);
      return d;
    };
    constexpr int kSteps = 11;  // h = 0.1 ... 1e-4
    std::vector<VecX> estimates;
    double h = 0.1;
    VecX coarse = central(h);
    for (int i = 1; i < kSteps; ++i) {
      h *= 0.5;
      const VecX fine = central(h);
      estimates.push_back((4.0 * fine - coarse) / 3.0);
      coarse = fine;
    }
    // An estimate's error: how far its neighbours on both sides are (one close neighbour
    // can be chance, in the noise of the small steps).
    for (int r = 0; r < 2 * nv; ++r) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 1; i + 1 < estimates.size(); ++i) {
        const double error = std::max(std::abs(estimates[i][r] - estimates[i - 1][r]),
                                      std::abs(estimates[i + 1][r] - estimates[i][r]));
        if (error < best) {
          best = error;
          out[r] = estimates[i][r];
        }
      }
    }
  };
  Fx.resize(2 * nv, 2 * nv);
  Fu.resize(2 * nv, step.nu());
  for (int i = 0; i < 2 * nv; ++i)
    column(
        [&](double h) {
          VecX e = VecX::Zero(nv);
          e[i % nv] = h;
          if (i < nv)
            step.compute(data, model.integrate(q, e), v, tau, lambda, none, dt, false);
          else
            step.compute(data, q, v + e, tau, lambda, none, dt, false);
        },
        Fx.col(i));
  for (int i = 0; i < step.nu(); ++i)
    column(
        [&](double h) {
          VecX t = tau, l = lambda;
          if (i < tau.size())
            t[i] += h;
          else
            l[i - tau.size()] += h;
          step.compute(data, q, v, t, l, none, dt, false);
        },
        Fu.col(i));
}

bool ModelCheckResult::passed() const {
  return mass_matrix <= dynamics_bound && bias <= dynamics_bound && jacobian <= dynamics_bound &&
         kinematics <= dynamics_bound && step_dx <= derivative_bound && step_du <= derivative_bound;
}

namespace {

/// Our coordinates and frames -> MuJoCo's, matched by name.
struct MujocoIndices {
  std::vector<int> q, v, sites;
};
MujocoIndices mujocoIndices(const RobotModel& model, const mjModel* m, const std::string& urdf_path) {
  MujocoIndices mj;
  std::vector<int>& qmap = mj.q;
  std::vector<int>& vmap = mj.v;
  qmap.resize(model.nq);
  vmap.resize(model.nv);
  for (int k = 0; k < model.nbase_q; ++k) qmap[k] = k;
  for (int k = 0; k < model.nbase_v; ++k) vmap[k] = k;
  for (int i = 1; i < static_cast<int>(model.bodies.size()); ++i) {
    const int jid = mj_name2id(m, mjOBJ_JOINT, model.bodies[i].joint_name.c_str());
    if (jid < 0)
      throw ModelError(urdf_path + ": joint '" + model.bodies[i].joint_name + "' missing in MuJoCo");
    qmap[model.bodies[i].idx_q] = m->jnt_qposadr[jid];
    vmap[model.bodies[i].idx_v] = m->jnt_dofadr[jid];
  }
  std::vector<int>& sites = mj.sites;
  sites.resize(model.frames.size());
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    sites[f] = mj_name2id(m, mjOBJ_SITE, model.frames[f].name.c_str());
    if (sites[f] < 0)
      throw ModelError(urdf_path + ": frame '" + model.frames[f].name + "' missing in MuJoCo");
  }
  return mj;
}

/// The contact frames to check the step with: the options', else the tips of the chains.
std::vector<int> contactFrames(const RobotModel& model, const ModelCheckOptions& options) {
  std::vector<int> contacts;
  if (options.contact_frames.empty()) {
    // The tips of the chains: leaf links on bodies with no moving child (a camera or a
    // rotor on the trunk or a thigh is no contact).
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
      const Frame& frame = model.frames[f];
      const Body& body = model.bodies[frame.body];
      if (frame.leaf && frame.body != 0 && body.subtree_end == frame.body + 1)
        contacts.push_back(static_cast<int>(f));
    }
  } else {
    for (const auto& name : options.contact_frames) contacts.push_back(model.frameId(name));
  }
  return contacts;
}

/// Frame placements and Jacobians (data's kinematics computed) against MuJoCo's sites at
/// the state in d.
void compareFrames(const RobotModel& model, const RobotData& data, const mjModel* m, const mjData* d,
                   const MujocoIndices& mj, ModelCheckResult& r) {
  const std::vector<int>& sites = mj.sites;
  const std::vector<int>& vmap = mj.v;
  MatX J(6, model.nv), Jmj(6, model.nv);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Transform X = framePlacement(model, data, static_cast<int>(f));
    MatX pose(3, 4), pose_mj(3, 4);
    pose << X.R, X.p;
    for (int a = 0; a < 3; ++a) {
      pose_mj(a, 3) = d->site_xpos[3 * sites[f] + a];
      for (int b = 0; b < 3; ++b) pose_mj(a, b) = d->site_xmat[9 * sites[f] + 3 * a + b];
    }
    r.kinematics = std::max(r.kinematics, relativeError(pose, pose_mj));
    frameJacobian(model, data, static_cast<int>(f), J);
    mj_jac(m, d, jacp.data(), jacr.data(), d->site_xpos + 3 * sites[f], m->site_bodyid[sites[f]]);
    for (int k = 0; k < model.nv; ++k)
      for (int a = 0; a < 3; ++a) {
        Jmj(a, k) = jacp[a * m->nv + vmap[k]];
        Jmj(3 + a, k) = jacr[a * m->nv + vmap[k]];
      }
    if (Jmj.cwiseAbs().maxCoeff() > 0.0) r.jacobian = std::max(r.jacobian, relativeError(J, Jmj));
  }
}

}  // namespace

ModelCheckResult checkModel(const std::string& urdf_path, const UrdfOptions& urdf_options,
                            const ModelCheckOptions& options) {
  // MuJoCo rejects unrealisable inertias; both sides get the same balanced ones (the
  // loader warns about each link it changes).
  UrdfOptions urdf = urdf_options;
  urdf.balance_inertia = true;
  const RobotModel model = loadUrdf(urdf_path, urdf);
  MjcfOptions mjcf_options;
  mjcf_options.urdf = urdf;
  mjcf_options.floor = false;
  mjcf_options.motors = false;
  // Massless links between two joints are common; 1e-12 kg and 1e-14 kg m^2 let MuJoCo
  // load them and change M by far less than the 1e-9 relative bound.
  mjcf_options.min_body_mass = 1e-12;
  mjcf_options.min_body_inertia = 1e-14;
  const auto m = loadMujoco(mjcfFromLoadedUrdf(urdf_path, mjcf_options, model.base), urdf_path);
  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m.get()));
  if (m->nv != model.nv || m->nq != model.nq)
    throw ModelError(urdf_path + ": MuJoCo built nq=" + std::to_string(m->nq) +
                     ", nv=" + std::to_string(m->nv) + " but dwmpc has nq=" + std::to_string(model.nq) +
                     ", nv=" + std::to_string(model.nv));

  const MujocoIndices mj = mujocoIndices(model, m.get(), urdf_path);
  const std::vector<int>& qmap = mj.q;
  const std::vector<int>& vmap = mj.v;

  ModelCheckResult r;
  const std::vector<int> contacts = contactFrames(model, options);
  for (int c : contacts) r.contact_frames.push_back(model.frames[c].name);

  RobotData data(model);
  EulerStep step(model, contacts);
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  MatX Mmj(model.nv, model.nv), Mours(model.nv, model.nv);
  std::vector<mjtNum> dense(m->nv * m->nv);
  const int deriv_samples = options.derivative_samples < 0 ? options.samples : options.derivative_samples;

  for (int s = 0; s < options.samples; ++s) {
    const VecX q = model.randomConfiguration(rng);
    VecX v(model.nv);
    for (int k = 0; k < model.nv; ++k) v[k] = normal(rng);
    for (int k = 0; k < model.nq; ++k) d->qpos[qmap[k]] = q[k];
    for (int k = 0; k < model.nv; ++k) d->qvel[vmap[k]] = v[k];
    mj_forward(m.get(), d.get());

    mj_fullM(m.get(), dense.data(), d->qM);
    for (int a = 0; a < model.nv; ++a)
      for (int b = 0; b < model.nv; ++b) Mmj(a, b) = dense[vmap[a] * m->nv + vmap[b]];
    Mours = crba(model, data, q);
    r.mass_matrix = std::max(r.mass_matrix, relativeError(Mours, Mmj));

    VecX bmj(model.nv);
    for (int a = 0; a < model.nv; ++a) bmj[a] = d->qfrc_bias[vmap[a]];
    r.bias = std::max(r.bias, relativeError(bias(model, data, q, v), bmj));

    forwardKinematics(model, data, q);
    compareFrames(model, data, m.get(), d.get(), mj, r);

    if (s < deriv_samples) {
      VecX tau(model.nj), lambda(3 * contacts.size());
      for (int j = 0; j < model.nj; ++j) tau[j] = normal(rng) * std::min(model.bodies[j + 1].effort, 10.0);
      for (int k = 0; k < lambda.size(); ++k) lambda[k] = normal(rng) * 20.0;
      step.compute(data, q, v, tau, lambda, VecX(), options.dt, true);
      const MatX Fx = step.Fx(), Fu = step.Fu();
      MatX Fx_fd, Fu_fd;
      stepDerivativesByDifferences(model, data, step, q, v, tau, lambda, options.dt, Fx_fd, Fu_fd);
      r.step_dx = std::max(r.step_dx, relativeError(Fx, Fx_fd));
      if (Fu.size() > 0) r.step_du = std::max(r.step_du, relativeError(Fu, Fu_fd));
    }
  }
  r.samples = options.samples;
  r.nq = model.nq;
  r.nv = model.nv;
  r.dynamics_bound = options.dynamics_bound;
  r.derivative_bound = options.derivative_bound;
  return r;
}

}  // namespace dwmpc
