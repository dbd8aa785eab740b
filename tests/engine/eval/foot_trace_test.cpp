#include "engine/eval/foot_trace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/eval/evaluation.h"
#include "tests/support/evaluation_fixtures.h"

namespace dyret {
namespace {

/// A body walking `speed` m/s along its heading `yaw` for `rows` periods of 0.1 s; every foot on
/// the ground and still unless a test moves it.
std::vector<FootTraceRow> walk(int rows, double speed, double yaw = 0.0) {
  const Eigen::Vector3d heading(-std::sin(yaw), std::cos(yaw), 0.0);
  std::vector<FootTraceRow> trace(std::size_t(rows), FootTraceRow{});
  for (int i = 0; i < rows; ++i) {
    FootTraceRow& r = trace[std::size_t(i)];
    r.time_s = 0.1 * i;
    r.walking = true;
    r.yaw_rad = yaw;
    r.body_m = heading * speed * r.time_s;
    r.body_velocity_m_per_s = heading * speed;
    r.contact = {true, true, true, true};
  }
  return trace;
}

TEST(StanceSlip, CountsWhatTheFeetSlidOnTheGroundTheBodysWay) {
  std::vector<FootTraceRow> trace = walk(101, 0.1);  // 1 m in 10 s along +y
  for (std::size_t i = 0; i < trace.size(); ++i) {
    trace[i].feet_m[0].y() = 0.001 * double(i);    // slides along with the body, 0.1 m
    trace[i].feet_m[2].y() = -0.0005 * double(i);  // slips back, 0.05 m
    trace[i].feet_m[3].y() = 0.02 * double(i);     // in the air: not sliding
    trace[i].contact[3] = false;
  }
  const StanceSlip slip = stanceSlip(trace);
  EXPECT_NEAR(slip.body_travel_m, 1.0, 1e-9);
  EXPECT_NEAR(slip.moving_s, 10.0, 1e-9);
  EXPECT_NEAR(slip.slid_m[0], 0.1, 1e-9);
  EXPECT_NEAR(slip.slid_m[1], 0.0, 1e-12);
  EXPECT_NEAR(slip.slid_m[2], -0.05, 1e-9);
  EXPECT_NEAR(slip.slid_m[3], 0.0, 1e-12);
  EXPECT_NEAR(slip.stance_s[0], 10.0, 1e-9);
  EXPECT_NEAR(slip.stance_s[3], 0.0, 1e-12);
  EXPECT_NEAR(slip.shareOfTravel(0), 0.1, 1e-9);
  EXPECT_NEAR(slip.shareOfTravel(2), -0.05, 1e-9);
}

// Walking back, the body's way is backwards: a foot dragged along is still "its way".
TEST(StanceSlip, WalkingBackTheBodysWayIsBackwards) {
  std::vector<FootTraceRow> trace = walk(101, -0.1);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    trace[i].feet_m[1].y() = -0.001 * double(i);
  }
  const StanceSlip slip = stanceSlip(trace);
  EXPECT_NEAR(slip.body_travel_m, 1.0, 1e-9);
  EXPECT_NEAR(slip.slid_m[1], 0.1, 1e-9);
}

// A body turned a quarter turn walks along -x; its sideways sway is not travel, nor a foot's
// sideways slide a slide its way.
TEST(StanceSlip, GoesAlongTheHeadingNotTheSway) {
  const double yaw = std::acos(-1.0) / 2.0;
  std::vector<FootTraceRow> trace = walk(101, 0.1, yaw);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double sway = 0.02 * std::sin(double(i));
    trace[i].body_m.y() += sway;
    trace[i].feet_m[0].y() = sway;
  }
  const StanceSlip slip = stanceSlip(trace);
  EXPECT_NEAR(slip.body_travel_m, 1.0, 1e-9);
  EXPECT_NEAR(slip.slid_m[0], 0.0, 1e-9);
}

TEST(StanceSlip, LeavesOutStandingAndTheStartPose) {
  std::vector<FootTraceRow> trace = walk(101, 0.1);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    trace[i].feet_m[0].y() = 0.001 * double(i);
    trace[i].walking = i >= 50;  // the first 5 s move to the start pose
  }
  const StanceSlip slip = stanceSlip(trace);
  EXPECT_NEAR(slip.body_travel_m, 0.5, 1e-9);
  EXPECT_NEAR(slip.slid_m[0], 0.05, 1e-9);
  const StanceSlip standing = stanceSlip(walk(101, 0.001));  // 1 mm/s: not walking
  EXPECT_EQ(standing.moving_s, 0.0);
  EXPECT_EQ(standing.shareOfTravel(0), 0.0);
}

TEST(FootTraceCsv, HasAHeaderAndOneLineOfEveryColumnPerRow) {
  const std::string csv = footTraceCsv(walk(3, 0.1));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("time_s,walking,body_x_m,", 0), 0U) << header;
  EXPECT_NE(header.find(",bl_contact,bl_fz_n"), std::string::npos) << header;
  const auto columns = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',') + 1;
  };
  std::size_t start = csv.find('\n') + 1;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    EXPECT_EQ(columns(csv.substr(start, end - start)), columns(header));
    start = end + 1;
  }
}

// A real walk traced through the evaluation's observers: every control period is a row, the
// walk's rows are marked, and the body's travel in them is the walk's distance.
TEST(FootTrace, OfASimulatedWalkCoversTheWalk) {
  std::vector<FootTraceRow> trace;
  bool walking = false;
  EvaluationEnvironment environment = test::labCarpet();
  const EvaluationResult result = evaluateInSimulation(
      test::dyretModel(), test::preset("p2-base"), *findProtocol("p4"), environment, 1,
      [&](const PhysicsWorld& world, const SensorSuite&) {
        trace.push_back(footTraceRow(world, walking));
      },
      [&](ProtocolStage stage, WalkDirection) { walking = stage == ProtocolStage::kWalk; });
  ASSERT_EQ(result.status, EvaluationStatus::kOk) << result.reason;
  const auto walked =
      std::count_if(trace.begin(), trace.end(), [](const FootTraceRow& r) { return r.walking; });
  EXPECT_GT(walked, 0);
  EXPECT_LT(walked, std::ptrdiff_t(trace.size()));  // it stood and moved to the start pose first
  EXPECT_FALSE(trace.front().walking);
  EXPECT_TRUE(trace.back().walking);
  const StanceSlip slip = stanceSlip(trace);
  EXPECT_NEAR(slip.body_travel_m, result.distance_m, 0.05 * result.distance_m);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_GT(slip.stance_s[std::size_t(leg)], 0.5 * slip.moving_s) << leg;
    EXPECT_LT(std::abs(slip.shareOfTravel(leg)), 0.5) << leg;
  }
}

}  // namespace
}  // namespace dyret
