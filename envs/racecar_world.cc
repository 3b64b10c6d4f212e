#include "envs/racecar_world.h"

#include <algorithm>
#include <cmath>

namespace ponder {
namespace {

// Geometry and masses of PyBullet's racecar_differential.urdf, in the car's
// base frame (the chassis centre of mass, 0.2 m ahead of the chassis link).
constexpr double kCarMass = 6.3876;  // whole car: raycast wheels are massless
const btVector3 kCarInertia(0.0412, 0.1231, 0.1566);
constexpr double kWheelRadius = 0.05;
constexpr double kFrontAxleX = 0.1253;
constexpr double kRearAxleX = -0.1997;
constexpr double kHalfTrack = 0.1225;
// Chassis hull: x in [-0.04, 0.365] of the chassis link frame.
const btVector3 kHullCentre(0.1625 - 0.2, 0.0, 0.0);
const btVector3 kHullHalfExtents(0.2025, 0.1, 0.03);
constexpr double kHullMargin = 0.005;
// Suspension rays start this far above the wheel centre; with the rest length
// below, the settled base sits at the original's 0.051 m.
constexpr double kHardPointHeight = 0.05;
constexpr double kSuspensionRestLength = 0.0535;
constexpr double kSuspensionTravelCm = 4.0;
const btVector3 kCarStart(0.2, 0.0, 0.2);

constexpr double kBallRadius = 0.5;
constexpr double kBallMass = 10.0;
constexpr double kBallStartHeight = 1.0;
constexpr int kSettleSteps = 100;

// Wheel order: front left, front right, rear left, rear right.
constexpr int kNumWheels = 4;
bool IsFront(int wheel) { return wheel < 2; }

void SaveVector(const btVector3& v, std::vector<double>* out) {
  out->insert(out->end(), {v.x(), v.y(), v.z()});
}
void SaveTransform(const btTransform& t, std::vector<double>* out) {
  for (int row = 0; row < 3; ++row) SaveVector(t.getBasis()[row], out);
  SaveVector(t.getOrigin(), out);
}
void SaveBody(const btRigidBody& body, std::vector<double>* out) {
  SaveTransform(body.getCenterOfMassTransform(), out);
  SaveVector(body.getLinearVelocity(), out);
  SaveVector(body.getAngularVelocity(), out);
  SaveTransform(body.getInterpolationWorldTransform(), out);
  SaveVector(body.getInterpolationLinearVelocity(), out);
  SaveVector(body.getInterpolationAngularVelocity(), out);
}

// Reads values in the order the Save* functions wrote them.
class StateReader {
 public:
  explicit StateReader(absl::Span<const double> state) : state_(state) {}
  double Scalar() { return state_[next_++]; }
  btVector3 Vector() {
    const double x = Scalar(), y = Scalar(), z = Scalar();
    return btVector3(x, y, z);
  }
  btTransform Transform() {
    const btVector3 r0 = Vector(), r1 = Vector(), r2 = Vector();
    const btMatrix3x3 basis(r0.x(), r0.y(), r0.z(), r1.x(), r1.y(), r1.z(),
                            r2.x(), r2.y(), r2.z());
    return btTransform(basis, Vector());
  }
  void Body(btRigidBody* body) {
    const btTransform transform = Transform();
    body->setLinearVelocity(Vector());
    body->setAngularVelocity(Vector());
    // Also refreshes the world inertia tensor, as integration does.
    body->setCenterOfMassTransform(transform);
    body->setInterpolationWorldTransform(Transform());
    body->setInterpolationLinearVelocity(Vector());
    body->setInterpolationAngularVelocity(Vector());
  }

 private:
  absl::Span<const double> state_;
  size_t next_ = 0;
};

void PlaceAtRest(btRigidBody* body, const btVector3& position) {
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
  body->setCenterOfMassTransform(
      btTransform(btMatrix3x3::getIdentity(), position));
}

}  // namespace

// Casts the suspension rays against the ground plane z = 0 directly: the
// wheels only ever stand on the ground, and this keeps the rays independent
// of the broadphase and of the chassis' own hull.
class RaceCarWorld::GroundRaycaster : public btVehicleRaycaster {
 public:
  explicit GroundRaycaster(btRigidBody* ground) : ground_(ground) {}

  void* castRay(const btVector3& from, const btVector3& to,
                btVehicleRaycasterResult& result) override {
    if (from.z() < 0.0 || to.z() > 0.0 || from.z() == to.z()) return nullptr;
    const double fraction = from.z() / (from.z() - to.z());
    result.m_hitPointInWorld = from.lerp(to, fraction);
    result.m_hitPointInWorld.setZ(0.0);
    result.m_hitNormalInWorld = btVector3(0, 0, 1);
    result.m_distFraction = fraction;
    return ground_;
  }

 private:
  btRigidBody* ground_;
};

RaceCarWorld::RaceCarWorld(const RaceCarParams& params)
    : params_(params),
      collision_config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(
          std::make_unique<btCollisionDispatcher>(collision_config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(
          dispatcher_.get(), broadphase_.get(), solver_.get(),
          collision_config_.get())) {
  world_->setGravity(btVector3(0, 0, -10));
  world_->getDispatchInfo().m_deterministicOverlappingPairs = true;

  ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  ground_ =
      std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
          0.0, nullptr, ground_shape_.get()));
  ground_->setFriction(0.5);
  world_->addRigidBody(ground_.get());

  BuildCar();

  ball_shape_ = std::make_unique<btSphereShape>(kBallRadius);
  btVector3 ball_inertia;
  ball_shape_->calculateLocalInertia(kBallMass, ball_inertia);
  ball_ =
      std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
          kBallMass, nullptr, ball_shape_.get(), ball_inertia));
  ball_->setFriction(0.5);
  ball_->setRollingFriction(0.03);
  ball_->setSpinningFriction(0.03);
  ball_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(ball_.get());
}

RaceCarWorld::~RaceCarWorld() {
  world_->removeAction(vehicle_.get());
  world_->removeRigidBody(ball_.get());
  world_->removeRigidBody(chassis_.get());
  world_->removeRigidBody(ground_.get());
}

void RaceCarWorld::BuildCar() {
  hull_shape_ = std::make_unique<btBoxShape>(kHullHalfExtents);
  hull_shape_->setMargin(kHullMargin);
  chassis_shape_ = std::make_unique<btCompoundShape>();
  chassis_shape_->addChildShape(
      btTransform(btMatrix3x3::getIdentity(), kHullCentre), hull_shape_.get());
  chassis_ =
      std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
          kCarMass, nullptr, chassis_shape_.get(), kCarInertia));
  chassis_->setFriction(0.5);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(chassis_.get());

  raycaster_ = std::make_unique<GroundRaycaster>(ground_.get());
  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = params_.suspension_stiffness;
  tuning.m_suspensionCompression = params_.suspension_damping;
  tuning.m_suspensionDamping = params_.suspension_damping;
  tuning.m_maxSuspensionTravelCm = kSuspensionTravelCm;
  tuning.m_maxSuspensionForce = 1e6;
  vehicle_ = std::make_unique<btRaycastVehicle>(tuning, chassis_.get(),
                                                raycaster_.get());
  vehicle_->setCoordinateSystem(/*right=*/1, /*up=*/2, /*forward=*/0);
  for (int wheel = 0; wheel < kNumWheels; ++wheel) {
    const bool front = IsFront(wheel);
    const btVector3 hard_point(front ? kFrontAxleX : kRearAxleX,
                               wheel % 2 == 0 ? kHalfTrack : -kHalfTrack,
                               kHardPointHeight);
    tuning.m_frictionSlip =
        front ? params_.front_friction_slip : params_.rear_friction_slip;
    btWheelInfo& info = vehicle_->addWheel(
        hard_point, /*wheelDirectionCS0=*/btVector3(0, 0, -1),
        /*wheelAxleCS=*/btVector3(0, -1, 0), kSuspensionRestLength,
        kWheelRadius, tuning, front);
    info.m_rollInfluence = params_.roll_influence;
  }
  world_->addAction(vehicle_.get());
}

void RaceCarWorld::Reset(double ball_x, double ball_y) {
  PlaceAtRest(chassis_.get(), kCarStart);
  PlaceAtRest(ball_.get(), btVector3(ball_x, ball_y, kBallStartHeight));
  steering_ = 0.0;
  for (int wheel = 0; wheel < kNumWheels; ++wheel) {
    btWheelInfo& info = vehicle_->getWheelInfo(wheel);
    info.m_steering = 0.0;
    info.m_rotation = 0.0;
    info.m_deltaRotation = 0.0;
    info.m_engineForce = 0.0;
    info.m_brake = 0.0;
  }
  PurgeCaches();
  // The original releases all motors during the settle: the car rolls free.
  for (int i = 0; i < kSettleSteps; ++i) world_->stepSimulation(kTimeStep, 0);
}

void RaceCarWorld::Substep(int fwd, double steering_target) {
  steering_ += params_.steering_lag * (steering_target - steering_);
  vehicle_->setSteeringValue(steering_, 0);
  vehicle_->setSteeringValue(steering_, 1);
  ApplyDrive(fwd);
  world_->stepSimulation(kTimeStep, 0);
}

void RaceCarWorld::ApplyDrive(int fwd) {
  const btTransform& chassis = chassis_->getCenterOfMassTransform();
  const double target =
      fwd * params_.top_speed *
      (1.0 - params_.cornering_speed_loss * std::abs(steering_));
  const double gain = fwd == 0 ? params_.brake_gain : params_.drive_gain;
  const double front_cos = std::cos(steering_);
  const double front_sin = std::sin(steering_);
  for (int first = 0; first < kNumWheels; first += 2) {
    const bool front = IsFront(first);
    // An open differential: one carrier speed (the mean of its wheels'
    // ground speeds), equal force on both wheels.
    double speed_sum = 0.0;
    for (int wheel = first; wheel < first + 2; ++wheel) {
      const btWheelInfo& info = vehicle_->getWheelInfo(wheel);
      const btVector3 heading =
          chassis.getBasis() *
          (front ? btVector3(front_cos, front_sin, 0) : btVector3(1, 0, 0));
      btVector3 contact = info.m_chassisConnectionPointCS;
      contact.setZ(-kWheelRadius);
      speed_sum += heading.dot(
          chassis_->getVelocityInLocalPoint(chassis.getBasis() * contact));
    }
    const double share =
        front ? params_.front_drive_share : 1.0 - params_.front_drive_share;
    const double force = share * gain * (target - 0.5 * speed_sum);
    vehicle_->applyEngineForce(0.5 * force, first);
    vehicle_->applyEngineForce(0.5 * force, first + 1);
  }
}

void RaceCarWorld::PurgeCaches() {
  // Emptying the broadphase lets resetPool() rewind its tree and proxy ids, so
  // the re-added bodies get the same ids and pair order every time.
  world_->removeRigidBody(ball_.get());
  world_->removeRigidBody(chassis_.get());
  world_->removeRigidBody(ground_.get());
  broadphase_->resetPool(dispatcher_.get());
  solver_->reset();
  world_->addRigidBody(ground_.get());
  world_->addRigidBody(chassis_.get());
  world_->addRigidBody(ball_.get());
}

// Of the wheel state only the rotation carries over between physics steps
// (it enters the wheel transforms whose axle feeds the friction); contacts,
// suspension and friction are recomputed from the chassis every step, and the
// engine forces are set before every step.
void RaceCarWorld::Save(std::vector<double>* out) const {
  SaveBody(*chassis_, out);
  SaveBody(*ball_, out);
  for (int wheel = 0; wheel < kNumWheels; ++wheel) {
    const btWheelInfo& info = vehicle_->getWheelInfo(wheel);
    out->insert(out->end(), {info.m_rotation, info.m_deltaRotation});
  }
  out->push_back(steering_);
}

void RaceCarWorld::Load(absl::Span<const double> state) {
  StateReader reader(state);
  reader.Body(chassis_.get());
  reader.Body(ball_.get());
  for (int wheel = 0; wheel < kNumWheels; ++wheel) {
    btWheelInfo& info = vehicle_->getWheelInfo(wheel);
    info.m_rotation = reader.Scalar();
    info.m_deltaRotation = reader.Scalar();
  }
  steering_ = reader.Scalar();
  vehicle_->setSteeringValue(steering_, 0);
  vehicle_->setSteeringValue(steering_, 1);
}

CarPose RaceCarWorld::Pose() const {
  const btTransform& t = chassis_->getCenterOfMassTransform();
  const btMatrix3x3& r = t.getBasis();
  return {t.getOrigin().x(), t.getOrigin().y(), std::atan2(r[1][0], r[0][0])};
}

btVector3 RaceCarWorld::BallPosition() const {
  return ball_->getCenterOfMassPosition();
}

btVector3 RaceCarWorld::BallInCarFrame() const {
  return chassis_->getCenterOfMassTransform().invXform(BallPosition());
}

double RaceCarWorld::ChassisBallDistance() const {
  const btVector3 p = BallInCarFrame() - kHullCentre;
  double outside2 = 0.0;
  double inside = kHullHalfExtents.x();
  for (int axis = 0; axis < 3; ++axis) {
    const double excess = std::abs(p[axis]) - kHullHalfExtents[axis];
    if (excess > 0.0) outside2 += excess * excess;
    inside = std::min(inside, -excess);
  }
  if (outside2 > 0.0) return std::sqrt(outside2) - kBallRadius;
  return -inside - kBallRadius;
}

}  // namespace ponder
