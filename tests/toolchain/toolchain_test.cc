// Proves that every third-party library Ponder builds on is found, links and
// behaves as the rest of the code assumes (double-precision Bullet, protobuf
// round trips, ZeroMQ delivery, Eigen arithmetic).
#include <btBulletDynamicsCommon.h>

#include <Eigen/Dense>
#include <string>
#include <zmq.hpp>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "proto/ponder.pb.h"

namespace ponder {
namespace {

TEST(ToolchainTest, BulletIsDoublePrecision) {
  EXPECT_EQ(sizeof(btScalar), sizeof(double));
  btVector3 v(1.0, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(v.length2(), 14.0);
}

TEST(ToolchainTest, BulletBodyFallsUnderGravity) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -10));
  btSphereShape shape(0.5);
  btVector3 inertia;
  shape.calculateLocalInertia(1.0, inertia);
  btDefaultMotionState motion(
      btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 10)));
  btRigidBody body(1.0, &motion, &shape, inertia);
  world.addRigidBody(&body);
  for (int i = 0; i < 100; ++i) world.stepSimulation(0.01, 0);
  // Free fall for 1 s from 10 m: z = 10 - 0.5 * 10 * 1^2 = 5 (to Euler error).
  EXPECT_NEAR(body.getWorldTransform().getOrigin().z(), 5.0, 0.1);
  world.removeRigidBody(&body);
}

TEST(ToolchainTest, EigenMatrixProduct) {
  Eigen::MatrixXf a(2, 2);
  a << 1, 2, 3, 4;
  Eigen::VectorXf x(2);
  x << 1, 1;
  Eigen::VectorXf y = a * x;
  EXPECT_FLOAT_EQ(y(0), 3.0f);
  EXPECT_FLOAT_EQ(y(1), 7.0f);
}

TEST(ToolchainTest, ZeromqDeliversOverInproc) {
  zmq::context_t context;
  zmq::socket_t server(context, zmq::socket_type::pair);
  zmq::socket_t client(context, zmq::socket_type::pair);
  server.bind("inproc://toolchain");
  client.connect("inproc://toolchain");
  client.send(zmq::buffer(std::string("hello")), zmq::send_flags::none);
  zmq::message_t message;
  ASSERT_TRUE(server.recv(message, zmq::recv_flags::none).has_value());
  EXPECT_EQ(message.to_string(), "hello");
}

TEST(ToolchainTest, ProtobufEnumCompiled) {
  EXPECT_EQ(proto::ProtocolVersion_Name(proto::PROTOCOL_VERSION_CURRENT),
            "PROTOCOL_VERSION_CURRENT");
}

TEST(ToolchainTest, AbseilStatusCarriesMessage) {
  absl::Status status = absl::InvalidArgumentError(absl::StrCat("bad ", 3));
  EXPECT_EQ(status.message(), "bad 3");
}

}  // namespace
}  // namespace ponder
