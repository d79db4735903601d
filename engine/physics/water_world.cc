// Bullet world set-up, the per-tick force model (pre-tick callback) and state checks.
#include "engine/physics/water_world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/physics/buoyancy.h"
#include "engine/physics/hydrodynamics.h"
#include "engine/physics/static_shapes.h"

namespace flotilla::physics {
namespace {

constexpr double kGravity_mps2 = 9.81;

Eigen::Vector3d to_eigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
btVector3 to_bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

// Shape shared by all boats of one model: the collision box, offset so the CoM is the origin.
struct ModelShape {
  std::unique_ptr<btBoxShape> box;
  std::unique_ptr<btCompoundShape> compound;
};

}  // namespace

PhysicsError::PhysicsError(std::string boat, double time_s, std::string cause)
    : std::runtime_error("physics diverged: boat '" + boat + "' at t=" + format_number(time_s) +
                         " s: " + cause),
      boat_(std::move(boat)),
      time_s_(time_s),
      cause_(std::move(cause)) {}

struct WaterWorld::Impl {
  struct Boat {
    std::string name;
    std::shared_ptr<const model::BoatModel> model;
    BuoyancyColumns columns;
    double draft_m = 0.0;
    std::unique_ptr<btRigidBody> body;
    ActuatorCommand cmd;
    ActuatorState act;
    bool powered = true;
    Eigen::Vector3d velocity_before_step = Eigen::Vector3d::Zero();  // of the CoM, world
  };

  WaterWorldOptions options;
  const fields::CurrentField* current = nullptr;
  const fields::WindField* wind = nullptr;
  double time_s = 0.0;

  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;

  std::vector<StaticBody> statics;
  std::map<const model::BoatModel*, ModelShape> shapes;
  std::vector<Boat> boats;

  std::vector<std::pair<int, int>> touching;  // sorted pairs in contact after the last step
  std::vector<ContactBegin> begun;

  bool full() const { return options.fidelity == world::Fidelity::kFull; }

  static void pre_tick(btDynamicsWorld* w, btScalar /*dt*/) {
    static_cast<Impl*>(w->getWorldUserInfo())->apply_forces();
  }

  void apply_forces() {
    world->clearForces();
    if (!options.apply_forces) return;
    const bool full_dof = full();
    if (full_dof) world->applyGravity();
    const Vec2 wind_w = wind ? wind->velocity() : Vec2::Zero();
    const double rho_g_default = kGravity_mps2;
    for (Boat& b : boats) {
      const model::BoatModel& m = *b.model;
      btRigidBody& body = *b.body;
      const btTransform& tr = body.getCenterOfMassTransform();
      const Eigen::Matrix3d rot = to_eigen(tr.getBasis());
      const Eigen::Vector3d com_w = to_eigen(tr.getOrigin());
      const Eigen::Vector3d v_w = to_eigen(body.getLinearVelocity());
      const Eigen::Vector3d w_w = to_eigen(body.getAngularVelocity());
      const Eigen::Vector3d v_b = rot.transpose() * v_w;
      const Eigen::Vector3d w_b = rot.transpose() * w_w;

      // Everything hydrodynamic uses the velocity relative to the local current.
      const Eigen::Vector3d origin_w = com_w - rot * m.com_m;
      const Vec2 c = current ? current->velocity(origin_w.head<2>(), time_s) : Vec2::Zero();
      const Eigen::Vector3d c_b = rot.transpose() * Eigen::Vector3d(c.x(), c.y(), 0.0);
      const Eigen::Vector3d lin_r = v_b - c_b;

      Wrench hydro = damping(m.hydro, lin_r, w_b, full_dof);
      const Eigen::Vector2d cf = crossflow(m.hydro, m.hull.length_m, b.draft_m, lin_r.y(), w_b.z());
      hydro.force.y() += cf.x();
      hydro.torque.z() += cf.y();

      // Air: velocity of the air relative to the boat, in the body frame.
      const Eigen::Vector3d air_b =
          rot.transpose() * Eigen::Vector3d(wind_w.x() - v_w.x(), wind_w.y() - v_w.y(), 0.0);
      const Eigen::Vector3d wd = wind_drag(m.wind, air_b.head<2>());
      hydro.force.x() += wd.x();
      hydro.force.y() += wd.y();
      hydro.torque.z() += wd.z();

      advance_actuators(m.actuators, b.cmd, b.powered, options.dt_s, b.act);
      hydro += actuator_wrench(m.actuators, m.com_m, -air_b.x(), b.act);

      // Added mass by stable per-axis scaling of the body-frame forces (never from accelerations),
      // with the added mass's Coriolis-centripetal forces (docs/physics.md, "Added mass").
      if (m.hydro.added_mass) {
        if (m.hydro.added_mass_coriolis) {
          const Eigen::Vector2d a = added_mass_coriolis(m.hydro, m.mass_kg, v_b, lin_r, w_b.z());
          hydro.force.x() += a.x();
          hydro.force.y() += a.y();
        }
        hydro.force.x() *= m.hydro.k_x;
        hydro.force.y() *= m.hydro.k_y;
        hydro.torque.z() *= m.hydro.k_yaw;
      }
      Eigen::Vector3d f_w = rot * hydro.force;
      Eigen::Vector3d t_w = rot * hydro.torque;
      if (full_dof) {
        Eigen::Vector3d fb, tb;
        buoyancy_wrench(b.columns, m.hydro.water_density_kgpm3 * rho_g_default, com_w, rot, 0.0, fb,
                        tb);
        f_w += fb;
        t_w += tb;
      }
      body.applyCentralForce(to_bt(f_w));
      body.applyTorque(to_bt(t_w));
    }
  }

  void check_states() {
    for (const Boat& b : boats) {
      const btRigidBody& body = *b.body;
      const Eigen::Vector3d p = to_eigen(body.getCenterOfMassPosition());
      const Eigen::Vector3d v = to_eigen(body.getLinearVelocity());
      const Eigen::Vector3d w = to_eigen(body.getAngularVelocity());
      if (!p.allFinite()) throw PhysicsError(b.name, time_s, "position is not finite");
      if (!v.allFinite()) throw PhysicsError(b.name, time_s, "velocity is not finite");
      if (!w.allFinite()) throw PhysicsError(b.name, time_s, "angular velocity is not finite");
      if (v.norm() > options.max_speed_mps) {
        throw PhysicsError(b.name, time_s,
                           "speed " + format_number(v.norm()) + " m/s exceeds the limit of " +
                               format_number(options.max_speed_mps) + " m/s");
      }
      if (w.norm() > options.max_angular_speed_radps) {
        throw PhysicsError(b.name, time_s,
                           "angular speed " + format_number(w.norm()) +
                               " rad/s exceeds the limit of " +
                               format_number(options.max_angular_speed_radps) + " rad/s");
      }
      if (full() && (p.z() < -5.0 || p.z() > 5.0)) {
        throw PhysicsError(
            b.name, time_s,
            "height " + format_number(p.z()) + " m is outside [-5, 5] m (sank or launched)");
      }
    }
  }

  // The horizontal speed at which boat `a` closed on body `o` (a boat, or a static shape when < 0)
  // along `normal_a` (the contact normal pointing from the other body into boat a).
  double approach_speed(int a, int o, const Eigen::Vector3d& normal_a) const {
    Eigen::Vector3d v = boats[static_cast<std::size_t>(a)].velocity_before_step;
    if (o >= 0) v -= boats[static_cast<std::size_t>(o)].velocity_before_step;
    const Eigen::Vector2d v_h = v.head<2>();
    const Eigen::Vector2d n_h = normal_a.head<2>();
    // A normal within ~17 deg of the vertical says little about the horizontal direction.
    if (n_h.norm() < 0.3) return v_h.norm();
    return std::max(0.0, -v_h.dot(n_h.normalized()));
  }

  void collect_contacts() {
    begun.clear();
    std::vector<std::pair<int, int>> now;
    std::vector<Vec2> where;
    std::vector<Eigen::Vector3d> normals;  // from the other body into the pair's first (a boat)
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* mf = dispatcher->getManifoldByIndexInternal(i);
      const int np = mf->getNumContacts();
      int deepest = -1;
      double depth = 0.01;
      for (int k = 0; k < np; ++k) {
        if (mf->getContactPoint(k).getDistance() < depth) {
          depth = mf->getContactPoint(k).getDistance();
          deepest = k;
        }
      }
      if (deepest < 0) continue;
      int a = mf->getBody0()->getUserIndex();
      int o = mf->getBody1()->getUserIndex();
      if (a < 0 && o < 0) continue;
      // Bullet's normal on body 1 points from body 1 towards body 0.
      Eigen::Vector3d normal = to_eigen(mf->getContactPoint(deepest).m_normalWorldOnB);
      if (a < o) {  // boat first; for two boats, the larger index first
        std::swap(a, o);
        normal = -normal;
      }
      now.emplace_back(a, o);
      const btVector3 pt = mf->getContactPoint(deepest).getPositionWorldOnA();
      where.emplace_back(pt.x(), pt.y());
      normals.push_back(normal);
    }
    // Manifold order is deterministic for a fresh world; sort for a canonical pair order.
    std::vector<std::size_t> order(now.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y) { return now[x] < now[y]; });
    std::vector<std::pair<int, int>> sorted;
    for (std::size_t i : order) {
      if (!sorted.empty() && sorted.back() == now[i]) continue;
      sorted.push_back(now[i]);
      if (!std::binary_search(touching.begin(), touching.end(), now[i])) {
        begun.push_back(ContactBegin{now[i].first, now[i].second, where[i],
                                     approach_speed(now[i].first, now[i].second, normals[i])});
      }
    }
    touching = std::move(sorted);
  }
};

WaterWorld::WaterWorld(const world::WorldSpec& spec, WaterWorldOptions options,
                       const fields::CurrentField* current, const fields::WindField* wind)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = options;
  s.current = current;
  s.wind = wind;
  s.config = std::make_unique<btDefaultCollisionConfiguration>();
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  s.solver->setRandSeed(0);
  s.world = std::make_unique<btDiscreteDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(),
                                                      s.solver.get(), s.config.get());
  s.world->setGravity(btVector3(0, 0, -kGravity_mps2));
  s.world->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  s.world->setInternalTickCallback(&Impl::pre_tick, &s, /*isPreTick=*/true);
  s.statics = build_static_bodies(spec);
  for (std::size_t i = 0; i < s.statics.size(); ++i) {
    s.statics[i].body->setUserIndex(-1 - static_cast<int>(i));
    s.world->addRigidBody(s.statics[i].body.get());
  }
}

WaterWorld::~WaterWorld() {
  Impl& s = *impl_;
  for (auto& b : s.boats) s.world->removeRigidBody(b.body.get());
  for (auto& st : s.statics) s.world->removeRigidBody(st.body.get());
}

int WaterWorld::add_boat(std::shared_ptr<const model::BoatModel> model, const std::string& name,
                         const BoatPlacement& placement) {
  Impl& s = *impl_;
  const model::BoatModel& m = *model;
  auto& shape = s.shapes[model.get()];
  if (!shape.compound) {
    const Eigen::Vector3d half = 0.5 * m.collision_box_m;
    shape.box = std::make_unique<btBoxShape>(to_bt(half));
    shape.compound = std::make_unique<btCompoundShape>();
    btTransform child;
    child.setIdentity();
    child.setOrigin(to_bt(m.collision_center_m - m.com_m));
    shape.compound->addChildShape(child, shape.box.get());
  }
  Impl::Boat b;
  b.name = name;
  b.model = model;
  b.columns = make_columns(m);
  b.draft_m = equilibrium_draft_m(m);
  b.act.vector_angle_rad = 0.0;

  const bool full = s.full();
  const double roll = full ? placement.roll_rad : 0.0;
  const double pitch = full ? placement.pitch_rad : 0.0;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(placement.yaw_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const double z = placement.z_m.value_or(-b.draft_m - m.hull.bottom_z_m);
  const Eigen::Vector3d origin(placement.position_m.x(), placement.position_m.y(), z);
  const Eigen::Vector3d com_w = origin + q * m.com_m;

  btTransform start;
  start.setIdentity();
  start.setOrigin(to_bt(com_w));
  start.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  btRigidBody::btRigidBodyConstructionInfo info(m.mass_kg, nullptr, shape.compound.get(),
                                                to_bt(m.inertia_kgm2));
  info.m_startWorldTransform = start;
  info.m_friction = 0.2;
  info.m_restitution = 0.3;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  b.body = std::make_unique<btRigidBody>(info);
  b.body->setActivationState(DISABLE_DEACTIVATION);
  b.body->setUserIndex(static_cast<int>(s.boats.size()));
  if (!full) {
    b.body->setLinearFactor(btVector3(1, 1, 0));
    b.body->setAngularFactor(btVector3(0, 0, 1));
    // Yaw-only motion has no gyroscopic term: skip Bullet's implicit solve for it.
    b.body->setFlags(b.body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  }
  const Eigen::Vector3d v_w = q * placement.velocity_body_mps;
  b.body->setLinearVelocity(to_bt(full ? v_w : Eigen::Vector3d(v_w.x(), v_w.y(), 0.0)));
  s.world->addRigidBody(b.body.get());
  s.boats.push_back(std::move(b));
  return static_cast<int>(s.boats.size()) - 1;
}

void WaterWorld::set_command(int boat, const ActuatorCommand& cmd) {
  impl_->boats.at(static_cast<std::size_t>(boat)).cmd = cmd;
}

void WaterWorld::set_powered(int boat, bool powered) {
  impl_->boats.at(static_cast<std::size_t>(boat)).powered = powered;
}

void WaterWorld::step(double time_s) {
  Impl& s = *impl_;
  s.time_s = time_s;
  for (Impl::Boat& b : s.boats) b.velocity_before_step = to_eigen(b.body->getLinearVelocity());
  s.world->stepSimulation(s.options.dt_s, 1, s.options.dt_s);
  s.time_s = time_s + s.options.dt_s;
  s.check_states();
  s.collect_contacts();
}

int WaterWorld::boat_count() const {
  return static_cast<int>(impl_->boats.size());
}

const std::string& WaterWorld::boat_name(int boat) const {
  return impl_->boats.at(static_cast<std::size_t>(boat)).name;
}

const model::BoatModel& WaterWorld::boat_model(int boat) const {
  return *impl_->boats.at(static_cast<std::size_t>(boat)).model;
}

BoatKinematics WaterWorld::kinematics(int boat) const {
  const Impl::Boat& b = impl_->boats.at(static_cast<std::size_t>(boat));
  const btTransform& tr = b.body->getCenterOfMassTransform();
  const btQuaternion bq = tr.getRotation();
  BoatKinematics k;
  k.orientation = Eigen::Quaterniond(bq.w(), bq.x(), bq.y(), bq.z()).normalized();
  const Eigen::Matrix3d rot = k.orientation.toRotationMatrix();
  k.position_m = to_eigen(tr.getOrigin()) - rot * b.model->com_m;
  const double qw = k.orientation.w(), qx = k.orientation.x(), qy = k.orientation.y(),
               qz = k.orientation.z();
  k.yaw_rad = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
  k.pitch_rad = std::asin(std::clamp(2.0 * (qw * qy - qz * qx), -1.0, 1.0));
  k.roll_rad = std::atan2(2.0 * (qw * qx + qy * qz), 1.0 - 2.0 * (qx * qx + qy * qy));
  k.velocity_world_mps = to_eigen(b.body->getLinearVelocity());
  k.velocity_body_mps = rot.transpose() * k.velocity_world_mps;
  k.angular_body_radps = rot.transpose() * to_eigen(b.body->getAngularVelocity());
  return k;
}

const ActuatorState& WaterWorld::actuator_state(int boat) const {
  return impl_->boats.at(static_cast<std::size_t>(boat)).act;
}

const ActuatorCommand& WaterWorld::command(int boat) const {
  return impl_->boats.at(static_cast<std::size_t>(boat)).cmd;
}

const std::vector<ContactBegin>& WaterWorld::contacts_begun() const {
  return impl_->begun;
}

const std::string& WaterWorld::static_name(int static_index) const {
  return impl_->statics.at(static_cast<std::size_t>(static_index)).name;
}

const WaterWorldOptions& WaterWorld::options() const {
  return impl_->options;
}

void WaterWorld::append_state(std::vector<double>& out) const {
  for (const auto& b : impl_->boats) {
    const btTransform& tr = b.body->getCenterOfMassTransform();
    const btQuaternion q = tr.getRotation();
    const btVector3 p = tr.getOrigin(), v = b.body->getLinearVelocity(),
                    w = b.body->getAngularVelocity();
    out.insert(out.end(),
               {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), v.x(), v.y(), v.z(), w.x(), w.y(),
                w.z(), b.act.fan_speed_rps[0], b.act.fan_speed_rps[1], b.act.vector_angle_rad});
  }
}

}  // namespace flotilla::physics
