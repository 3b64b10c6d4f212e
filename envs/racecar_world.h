// The Bullet physics behind the racecar environment: a ground plane, a 10 kg
// ball and a small four-wheel-drive car built as a btRaycastVehicle whose
// drive, steering lag and suspension are calibrated to PyBullet's racecar
// (see ../shared/spec/environments.md, "RaceCar").
//
//   RaceCarWorld world;
//   world.Reset(/*ball_x=*/1.0, /*ball_y=*/6.0);  // places and settles
//   world.PurgeCaches();                           // at every env-step
//   boundary for (int i = 0; i < 50; ++i) world.Substep(/*fwd=*/1,
//   /*steer=*/0.0); double distance = world.ChassisBallDistance();
//
// Exactness: the world's history is cut at every PurgeCaches() (contact
// manifolds, pair cache and solver warm starts are dropped, bodies re-added
// in a fixed order), so the state that matters between purges is exactly what
// Save() writes. Load() followed by PurgeCaches() therefore continues
// bit-identically to the run that was saved.
#ifndef PONDER_ENVS_RACECAR_WORLD_H_
#define PONDER_ENVS_RACECAR_WORLD_H_

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "absl/types/span.h"

namespace ponder {

// The car's calibration. The defaults reproduce the PyBullet reference; they
// are parameters only so that a calibration run can vary them.
struct RaceCarParams {
  // Drive: each axle pushes with gain * (target - axle speed), target being
  // fwd * top_speed, split between its two wheels as an open differential
  // does. gain = mass / time constant of the measured 0.38 s speed rise.
  double top_speed = 0.955;           // m/s, steady speed of the original
  double drive_gain = 6.3876 / 0.38;  // N per m/s, both axles together
  // Fraction of the gain on the front axle: its share of the static load,
  // as traction follows load.
  double front_drive_share = 0.614;
  // The gain while braking (fwd = 0 holds the wheels at rest); fitted to the
  // original's stop from 0.94 m/s within about 0.6 s.
  double brake_gain = 20.0;
  // The original's tyres slip in turns and it runs slower there than rigid
  // raycast wheels would; the drive target shrinks by this fraction per
  // radian of wheel angle.
  double cornering_speed_loss = 0.125;
  // Steering: the wheel angle follows 0.5 * steer by this fraction per
  // physics step.
  double steering_lag = 0.1;
  // Suspension, per unit chassis mass as btRaycastVehicle defines it.
  double suspension_stiffness = 1000.0;
  double suspension_damping = 12.0;
  // Tyre grip limit (btRaycastVehicle's friction slip), front and rear: the
  // original's wheel friction times the ground's 0.5.
  double front_friction_slip = 0.4;
  double rear_friction_slip = 0.25;
  // Height of the side-force application point relative to the centre of
  // mass (btRaycastVehicle's roll influence).
  double roll_influence = 0.1;
};

// The car's base pose: the chassis centre of mass in the world frame.
struct CarPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

class RaceCarWorld {
 public:
  static constexpr double kTimeStep = 0.01;  // s per physics step
  // Doubles written by Save().
  static constexpr int kStateSize = 2 * 36 + 4 * 2 + 1;

  // The world is only meaningful after the first Reset().
  explicit RaceCarWorld(const RaceCarParams& params = RaceCarParams());
  ~RaceCarWorld();
  RaceCarWorld(const RaceCarWorld&) = delete;
  RaceCarWorld& operator=(const RaceCarWorld&) = delete;

  // Puts the car at the origin facing +x and the ball at (ball_x, ball_y, 1),
  // then runs the 100 uncontrolled settle steps of the original reset.
  void Reset(double ball_x, double ball_y);

  // One physics step with the drive command fwd in {-1, 0, 1} (0 holds the
  // wheels still) and the steering target angle in radians (+ = left).
  void Substep(int fwd, double steering_target);

  // Drops all cached contact and solver history; see the header comment.
  void PurgeCaches();

  // The complete dynamic state, kStateSize doubles.
  void Save(std::vector<double>* out) const;
  // Loads what Save() wrote; `state` must hold kStateSize values.
  void Load(absl::Span<const double> state);

  CarPose Pose() const;
  btVector3 BallPosition() const;
  // The ball centre in the car's base frame (x forward, y left).
  btVector3 BallInCarFrame() const;
  // Distance from the chassis hull to the ball surface; negative when they
  // interpenetrate.
  double ChassisBallDistance() const;

 private:
  class GroundRaycaster;

  void BuildCar();
  void ApplyDrive(int fwd);

  RaceCarParams params_;
  double steering_ = 0.0;  // current front wheel angle (the lag state)

  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;

  std::unique_ptr<btStaticPlaneShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  std::unique_ptr<btBoxShape> hull_shape_;
  std::unique_ptr<btCompoundShape> chassis_shape_;
  std::unique_ptr<btRigidBody> chassis_;
  std::unique_ptr<btSphereShape> ball_shape_;
  std::unique_ptr<btRigidBody> ball_;
  std::unique_ptr<GroundRaycaster> raycaster_;
  std::unique_ptr<btRaycastVehicle> vehicle_;
};

}  // namespace ponder

#endif  // PONDER_ENVS_RACECAR_WORLD_H_
