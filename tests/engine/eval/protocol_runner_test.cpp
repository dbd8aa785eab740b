// The simulated evaluation gives the same bits, whatever is refactored: digests of every field of
// walks there and back, the forward-axis protocol, a fall, a low voltage, rough ground with the
// raw samples kept, and the observer's calls. First taken from the evaluation loop the protocol
// runner replaced (commit b99c33b, equal through the runner); retaken on purpose when the servo
// model became the Dynamixel's position loop driving a DC motor (a change of physics), and when
// the IMU's Euler angles became the Xsens convention (the physics unchanged: the same digests with
// the old angles; the stability and tilt samples changed), and when the URDF's masses moved to
// where the robot's Gazebo xacro puts them (a change of the robot).
#include <gtest/gtest.h>


#include "engine/eval/evaluation.h"
#include "tests/support/evaluation_fixtures.h"
#include "tests/support/result_digest.h"

namespace dyret {
namespace {

using test::dyretModel;
using test::labCarpet;
using test::preset;

struct GoldenCase {
  const char* name;
  Candidate candidate;
  const char* protocol;
  EvaluationEnvironment environment;
  std::uint64_t noise_seed;
  std::uint64_t digest;
};


EvaluationEnvironment at(double voltage_v) {
  EvaluationEnvironment e = labCarpet();
  e.voltage_v = voltage_v;
  return e;
}

EvaluationEnvironment gravelWithSamples() {
  EvaluationEnvironment e = labCarpet();
  e.surface = *findSurfacePreset("gravel");
  e.terrain_seed = 7;
  e.keep_samples = true;
  return e;
}

/// The base gait on the built-in robot's tall legs (40 / 76 mm), as the digest was taken (the
/// preset is now dyret-2018's tall, 20 / 76 mm).
Candidate baseOnBuiltInTallLegs() {
  Candidate c = preset("p2-base");
  c.morphology = Morphology::uniform(40.0, 76.0, MorphologyLimits{});
  return c;
}

TEST(ProtocolRunner, SimulatedEvaluationsGiveTheSameBitsAsBefore) {
  const std::vector<GoldenCase> cases = {
      {"p2-base p3", preset("p2-base"), "p3", labCarpet(), 1, 0x48c7e5bc9bca9939ULL},
      {"p2-base-tall p4", baseOnBuiltInTallLegs(), "p4", labCarpet(), 3, 0xeff99283c26b52edULL},
      {"p2-extended p3 10 V", preset("p2-extended"), "p3", at(10.0), 2, 0x5b2e058b3459c7c7ULL},
      {"falling p3", test::unfollowableGait(), "p3", test::weakRobotAt10V(), 1,
       0xa2b4fb42251d65abULL},
      {"p2-base final gravel samples", preset("p2-base"), "final", gravelWithSamples(), 5,
       0xfe9329bcf899a253ULL},
  };
  for (const GoldenCase& c : cases) {
    int observed = 0;
    const EvaluationResult r =
        evaluateInSimulation(dyretModel(), c.candidate, *findProtocol(c.protocol), c.environment,
                             c.noise_seed, [&](const PhysicsWorld&, const SensorSuite&) {
                               ++observed;
                             });
    test::Digest d;
    d.add(test::digestOf(r));
    d.add(observed);
    EXPECT_EQ(d.value(), c.digest) << c.name << ": digest 0x" << std::hex << d.value() << " " << statusName(r.status) << " " << r.reason;
  }
}

}  // namespace
}  // namespace dyret
