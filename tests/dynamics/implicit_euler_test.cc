#include "symmat/dynamics/implicit_euler.h"

#include <gtest/gtest.h>

#include "symmat/dynamics/markers.h"
#include "symmat/dynamics/rest_acceleration.h"
#include "symmat/dynamics/scenario.h"
#include "tests/dynamics/dynamics_fixture.h"

namespace symmat {
namespace testing {
namespace {

TEST(ImplicitEuler, FirstStepFromRestSolvesTheRestAccelerationSystem) {
  DynamicsScene scene;
  const int V = scene.mesh.num_nodes(), T = scene.mesh.num_tets();
  const Eigen::VectorXd s = UniformVector(T, 1, 0.3, 1.0), r = UniformVector(V, 2, 0.5, 2.0);
  const Eigen::VectorXd f = scene.Load("random:3");
  ImplicitEulerOptions options;
  options.model = ElasticityModel::kLinear;
  ImplicitEuler euler(*scene.setup, s, r, options);
  std::string error;
  ASSERT_TRUE(euler.Initialize(&error)) << error;
  ASSERT_TRUE(euler.Step(f, &error)) << error;
  RestAccelerationSystem system(*scene.setup, s, options.time_step);
  Eigen::MatrixXd a;
  ASSERT_TRUE(system.Initialize(&error) && system.Accelerations(r, f, &a, &error)) << error;
  EXPECT_LT((euler.velocity() / options.time_step - a.col(0)).norm(), 1e-10 * a.norm());
}

double RunAndCheckEnergyDecay(const DynamicsScene& scene, ElasticityModel model,
                              double initial_speed) {
  ImplicitEulerOptions options;
  options.model = model;
  options.alpha = 0.5;
  options.beta = 1e-3;
  const int V = scene.mesh.num_nodes();
  ImplicitEuler euler(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()),
                      Eigen::VectorXd::Ones(V), options);
  std::string error;
  EXPECT_TRUE(euler.Initialize(&error)) << error;
  euler.SetState(Eigen::VectorXd::Zero(3 * V), initial_speed * UniformVector(3 * V, 7, -1, 1));
  double energy = euler.Energy();
  const double initial = energy;
  for (int step = 0; step < 40; ++step) {
    EXPECT_TRUE(euler.Step(Eigen::VectorXd::Zero(3 * V), &error)) << error;
    const double next = euler.Energy();
    EXPECT_LT(next, energy) << "step " << step;
    energy = next;
  }
  return energy / initial;
}

TEST(ImplicitEuler, WithoutLoadsAndWithDampingTheEnergyDecaysMonotonically) {
  DynamicsScene scene;
  EXPECT_LT(RunAndCheckEnergyDecay(scene, ElasticityModel::kLinear, 0.1), 0.9);
  EXPECT_LT(RunAndCheckEnergyDecay(scene, ElasticityModel::kCorotational, 0.1), 0.9);
}

TEST(ImplicitEuler, CorotationalEqualsLinearForSmallDisplacements) {
  DynamicsScene scene;
  const int V = scene.mesh.num_nodes();
  const Eigen::VectorXd f = 1e-4 * scene.Load("down_ends");
  Eigen::VectorXd u[2];
  for (ElasticityModel model : {ElasticityModel::kLinear, ElasticityModel::kCorotational}) {
    ImplicitEulerOptions options;
    options.model = model;
    ImplicitEuler euler(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()),
                        Eigen::VectorXd::Ones(V), options);
    std::string error;
    ASSERT_TRUE(euler.Initialize(&error)) << error;
    for (int step = 0; step < 20; ++step)
      ASSERT_TRUE(euler.Step(step < 3 ? f : Eigen::VectorXd::Zero(3 * V), &error));
    u[model == ElasticityModel::kLinear ? 0 : 1] = euler.displacement();
  }
  ASSERT_GT(u[0].norm(), 0);
  EXPECT_LT((u[1] - u[0]).norm(), 1e-4 * u[0].norm());
}

TEST(Scenario, ImpulseActsForItsStepsAndFlappingIsPeriodic) {
  Scenario impulse;
  impulse.num_impulse_steps = 2;
  EXPECT_EQ(ScenarioLoadFactor(impulse, 1, 0.01), 1.0);
  EXPECT_EQ(ScenarioLoadFactor(impulse, 2, 0.01), 0.0);
  Scenario flap;
  flap.kind = ScenarioKind::kFlapping;
  flap.period = 0.2;
  EXPECT_NEAR(ScenarioLoadFactor(flap, 5, 0.01), 1.0, 1e-12);
  EXPECT_NEAR(ScenarioLoadFactor(flap, 25, 0.01), ScenarioLoadFactor(flap, 5, 0.01), 1e-12);
}

TEST(Markers, PhaseSpreadSeesAShiftedMarkerAndNotEqualOnes) {
  const double dt = 0.01;
  const int frames = 200;
  std::vector<Eigen::MatrixXd> in_phase(2, Eigen::MatrixXd::Zero(frames, 3)), shifted = in_phase;
  for (int t = 0; t < frames; ++t) {
    in_phase[0](t, 2) = in_phase[1](t, 2) = std::sin(2 * M_PI * 3 * t * dt);
    shifted[0](t, 2) = std::sin(2 * M_PI * 3 * t * dt);
    shifted[1](t, 2) = std::sin(2 * M_PI * 3 * t * dt + 0.3);
  }
  const PhaseSpread same = MarkerPhaseSpread(in_phase, dt), apart = MarkerPhaseSpread(shifted, dt);
  EXPECT_NEAR(same.frequency, 3.0, 0.05);
  EXPECT_LT(same.spread, 1e-9);
  EXPECT_NEAR(apart.spread, 0.3, 0.02);
}

TEST(Markers, OneMarkerPerSymmetricPart) {
  DynamicsScene scene;
  const Markers markers = ChooseMarkers(scene.mesh, scene.mirror, scene.setup->node_is_fixed());
  ASSERT_EQ(markers.nodes.size(), 2u);
  // The tip x = +-1 of the box, and its mirror image on the other side.
  EXPECT_GT(std::abs(scene.mesh.V(markers.nodes[0], 0)), 0.9);
  EXPECT_NEAR(scene.mesh.V(markers.nodes[1], 0), -scene.mesh.V(markers.nodes[0], 0), 0.1);
}

}  // namespace
}  // namespace testing
}  // namespace symmat
