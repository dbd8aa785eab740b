// Runs the real dyret-cli and checks output and exit codes (0 ok, 2 bad input).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;
using test::slurp;

std::string preset(const std::string& name) {
  return test::gaitPreset(name).string();
}

TEST(Cli, IkPrintsTheRestPoseAngles) {
  const CliRun run = cli("ik --leg FL --target -80,0,-485");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_TRUE(json["reachable"].get<bool>());
  EXPECT_NEAR(json["coxa_rad"].get<double>(), 0.1635, 1e-3);
  EXPECT_NEAR(json["femur_rad"].get<double>(), 0.3611, 1e-3);
  EXPECT_NEAR(json["tibia_rad"].get<double>(), -0.6203, 1e-3);
}

TEST(Cli, IkUnreachableIsAResult) {
  const CliRun run = cli("ik --leg BR --target 80,0,-700");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_FALSE(nlohmann::json::parse(run.out)["reachable"].get<bool>());
  // With the longest legs the same target is reachable.
  const CliRun longer = cli("ik --leg BR --target 80,0,-600 --femur-ext 50 --tibia-ext 95");
  EXPECT_TRUE(nlohmann::json::parse(longer.out)["reachable"].get<bool>());
}

TEST(Cli, BadArgumentsExitTwoWithTheReason) {
  const struct {
    const char* args;
    const char* reason;
  } cases[] = {
      {"ik --leg XX --target 0,0,-400", "--leg"},
      {"ik --leg FL --target 1,2", "--target"},
      {"ik --leg FL --target a,b,c", "--target"},
      {"ik --leg FL --target 0,0,-400 --femur-ext 60", "--femur-ext"},
      {"ik --leg FL --target 0,0,-400 --tibia-ext -1", "--tibia-ext"},
      {"ik --leg FL", "--target"},
      {"nosuchcommand", ""},
      {"", ""},
      {"gait show /nonexistent.yaml", "no such file"},
      {"gait convert x.yaml --to xml", "--to"},
      {"gait trajectory /nonexistent.yaml --samples 0", "--samples"},
      {"model show /nonexistent.urdf", "no such file"},
      {"model show --morphology medium", "--morphology"},
      {"model show --morphology ''", "--morphology"},
      {"gait show x.yaml --morphology ''", "--morphology"},
      {"evaluate x.yaml --morphology ''", "--morphology"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.reason), std::string::npos) << c.args << ": " << run.err;
    EXPECT_EQ(run.out, "") << c.args;
  }
}

TEST(Cli, ModelShowPrintsTheBundledRobot) {
  const CliRun run = cli("model show");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("dyret"), std::string::npos);
  EXPECT_NE(run.out.find("5.186 kg"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("72.0 / 185.0 / 255.0"), std::string::npos) << run.out;
  const CliRun tall = cli("model show --morphology tall --json");
  ASSERT_EQ(tall.exit_code, 0) << tall.err;
  const auto json = nlohmann::json::parse(tall.out);
  EXPECT_EQ(json["legs"].size(), 4U);
  EXPECT_NEAR(json["legs"][0]["femur_mm"].get<double>(), 225.0, 1e-9);
  EXPECT_NEAR(json["legs"][0]["tibia_mm"].get<double>(), 331.0, 1e-9);
}

TEST(Cli, ModelShowRejectsAMalformedAndANonQuadrupedUrdf) {
  const auto dir = test::scratchDir("cli-urdf");
  std::ofstream(dir / "broken.urdf") << "<robot name=\"x\"><link name=\"a\"></robot>";
  std::ofstream(dir / "single.urdf") << "<robot name=\"x\"><link name=\"a\"/></robot>";
  const CliRun broken = cli("model show " + (dir / "broken.urdf").string());
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("broken.urdf: invalid URDF"), std::string::npos) << broken.err;
  const CliRun single = cli("model show " + (dir / "single.urdf").string());
  EXPECT_EQ(single.exit_code, 2);
  EXPECT_NE(single.err.find("not a DyRET-style quadruped"), std::string::npos) << single.err;
}

TEST(Cli, GaitShowAnalysesThePreset) {
  const CliRun run = cli("gait show " + preset("p2-base"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("theoretical speed  3.053 m/min"), std::string::npos) << run.out;
  // dyret-2018's controller lifted each foot for 10 % of the period: 185 mm in 90 % of it.
  EXPECT_NE(run.out.find("stance speed       3.382 m/min"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("every foot target reachable"), std::string::npos) << run.out;
  const CliRun json = cli("gait show " + preset("p2-base") + " --json --voltage 12");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto parsed = nlohmann::json::parse(json.out);
  EXPECT_NEAR(parsed["joints"]["coxa"]["servo_limit_rpm"].get<double>(), 63.0, 1e-9);
  EXPECT_TRUE(parsed["reachable"].get<bool>());
}

TEST(Cli, GaitShowRejectsABadFileWithItsLine) {
  const auto dir = test::scratchDir("cli-gait");
  std::ofstream(dir / "bad.yaml") << "format: dyret-gait/1\ncontroller: high_level\ngait:\n"
                                     "  step_length_mm: 900\n";
  const CliRun run = cli("gait show " + (dir / "bad.yaml").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.yaml:4: gait.step_length_mm: 900 is outside"), std::string::npos)
      << run.err;
}

TEST(Cli, GaitTrajectoryCsv) {
  const CliRun run = cli("gait trajectory " + preset("p2-base") + " --samples 10");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream lines(run.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "phase,leg,x_mm,y_mm,z_mm,coxa_rad,femur_rad,tibia_rad");
  int rows = 0;
  std::string first;
  while (std::getline(lines, line)) {
    if (rows == 0) {
      first = line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 40);
  // FL at phase 0: front ground point, spread outwards, on the ground, with the wag at t = 0.
  EXPECT_EQ(first.rfind("0,FL,-86.9", 0), 0U) << first;
  EXPECT_NE(first.find(",97.4"), std::string::npos) << first;
  EXPECT_NE(first.find(",-430.0000,"), std::string::npos) << first;
  // Unreachable targets print nan: a ground far below the legs.
  const auto dir = test::scratchDir("cli-trajectory");
  std::ofstream(dir / "deep.yaml") << "format: dyret-gait/1\ncontroller: high_level\n"
                                      "gait: {step_length_mm: 185, step_height_mm: 75, "
                                      "step_smoothing_mm: 50, frequency_hz: 0.275, "
                                      "lift_duration: 0.2, wag_phase: 0, wag_amplitude_x_mm: 15, "
                                      "wag_amplitude_y_mm: 10}\nground_height_mm: -700\n";
  const CliRun deep = cli("gait trajectory " + (dir / "deep.yaml").string() + " --samples 4");
  ASSERT_EQ(deep.exit_code, 0) << deep.err;
  EXPECT_NE(deep.out.find(",nan,nan,nan"), std::string::npos) << deep.out;
}

TEST(Cli, GaitConvertRoundTrips) {
  const auto dir = test::scratchDir("cli-convert");
  const CliRun json = cli("gait convert " + preset("conservative-individual") +
                          " --to json --out " + (dir / "g.json").string());
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const CliRun yaml = cli("gait convert " + (dir / "g.json").string() + " --to yaml");
  ASSERT_EQ(yaml.exit_code, 0) << yaml.err;
  const CliRun direct = cli("gait convert " + preset("conservative-individual") + " --to yaml");
  EXPECT_EQ(yaml.out, direct.out);
  const CliRun ros = cli("gait convert " + preset("p2-base") + " --to dyret-ros");
  ASSERT_EQ(ros.exit_code, 0) << ros.err;
  EXPECT_NE(ros.out.find("gaitType: highLevelSplineGait"), std::string::npos);
  EXPECT_NE(ros.out.find("femurLengths: [0]"), std::string::npos);
}

TEST(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(cli("--help").exit_code, 0);
  EXPECT_EQ(cli("--version").exit_code, 0);
  EXPECT_EQ(cli("gait trajectory --help").exit_code, 0);
}

}  // namespace
}  // namespace dyret

namespace dyret {
namespace {

TEST(CliEvaluate, PrintsTheJsonKeys) {
  const CliRun run = cli("evaluate " + preset("p2-base") + " --protocol p4 --json --seed 3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key :
       {"status", "ended_by", "speed_m_per_min", "stability", "cost_of_transport", "distance_m",
        "duration_s", "energy_j", "max_tilt_rad", "sim_steps", "wall_s"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["status"], "ok");
  // The same seed gives the same JSON (apart from the wall time).
  auto again = nlohmann::json::parse(
      cli("evaluate " + preset("p2-base") + " --protocol p4 --json --seed 3").out);
  auto first = json;
  first.erase("wall_s");
  again.erase("wall_s");
  EXPECT_EQ(first, again);
}

// --rotor-inertia walks the servos with their rotors: another walk, as deterministic.
TEST(CliEvaluate, RotorInertiaWalksTheServosWithTheirRotors) {
  const std::string args = "evaluate " + preset("p2-base") + " --protocol p4 --json --seed 3";
  const auto plain = nlohmann::json::parse(cli(args).out);
  const CliRun run = cli(args + " --rotor-inertia");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto rotors = nlohmann::json::parse(run.out);
  EXPECT_EQ(rotors["status"], "ok");
  EXPECT_NE(rotors["speed_m_per_min"], plain["speed_m_per_min"]);
  EXPECT_EQ(nlohmann::json::parse(cli(args + " --rotor-inertia").out)["speed_m_per_min"],
            rotors["speed_m_per_min"]);
}

// --trace writes every control period of the walk as CSV and tells how far the feet slid; the
// speed line compares the walk with the gait's stance speed.
TEST(CliEvaluate, TraceWritesTheFeetAndTellsHowFarTheySlid) {
  const auto dir = test::scratchDir("cli-trace");
  const auto csv = dir / "walk.csv";
  const CliRun run =
      cli("evaluate " + preset("p2-base") + " --protocol p4 --trace " + csv.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("of the gait's stance speed, 3.382)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("feet slid          the body's way"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(" FL "), std::string::npos) << run.out;
  const std::string text = slurp(csv.string());
  EXPECT_EQ(text.rfind("time_s,walking,body_x_m,", 0), 0U);
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 300);  // 10 s walk at 30 Hz and more

  // Nowhere to write it, or two engines at once: exit 2, and nothing left behind.
  const CliRun nowhere =
      cli("evaluate " + preset("p2-base") + " --protocol p4 --trace /nonexistent/dir/walk.csv");
  EXPECT_EQ(nowhere.exit_code, 2);
  EXPECT_NE(nowhere.err.find("/nonexistent/dir/walk.csv"), std::string::npos) << nowhere.err;
  const CliRun both = cli("evaluate " + preset("p2-base") + " --physics both --trace " +
                          (dir / "both.csv").string());
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--trace"), std::string::npos) << both.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "both.csv"));
}

// Both engines' walks side by side: the P2 base gait agrees within 10 % in speed.
TEST(CliEvaluate, PhysicsBothPrintsEachEnginesWalkAndTheirDifference) {
  const CliRun probe = cli("evaluate " + preset("p2-base") + " --physics mujoco --protocol p4");
  if (probe.err.find("this build has no mujoco") != std::string::npos) {
    GTEST_SKIP() << "no MuJoCo in this build";
  }
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  EXPECT_NE(probe.out.find("physics            mujoco"), std::string::npos) << probe.out;
  const CliRun run = cli("evaluate " + preset("p2-base") + " --physics both --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["bullet"]["status"], "ok");
  EXPECT_EQ(json["mujoco"]["status"], "ok");
  EXPECT_NE(json["bullet"]["speed_m_per_min"], json["mujoco"]["speed_m_per_min"]);
  EXPECT_LT(json["speed_difference"].get<double>(), 0.10);
}

TEST(CliEvaluate, BadArgumentsAndSurfaceFilesExitTwo) {
  const auto dir = test::scratchDir("cli-surface");
  std::ofstream(dir / "bad.yaml") << "format: dyret-surface/1\nname: x\nfriction: 9\n";
  // A 2019 gait on 40 mm femurs: too long for dyret-2018's 0-25 mm.
  std::string long_femurs = slurp(preset("p2-base"));
  long_femurs.replace(long_femurs.find("robot: dyret-2018"), 17, "robot: dyret-2019");
  long_femurs.replace(long_femurs.find("femur_extension_mm: 0"), 21, "femur_extension_mm: 40");
  std::ofstream(dir / "long-femurs.yaml") << long_femurs;
  // Fitted on dyret-2018: not a calibration of dyret-2019.
  std::ofstream(dir / "cal-2018.yaml")
      << "format: dyret-calibration/1\nrobot: dyret-2018\nsim: {servo_backlash_rad: 0.002}\n";
  std::ofstream(dir / "cal-2019.yaml")
      << "format: dyret-calibration/1\nrobot: dyret-2019\nsim: {servo_friction_nm: 0.1}\n";
  const std::string experiment =
      (test::resources() / "experiments" / "p4-complexity-0.yaml").string();
  const struct {
    std::string args;
    const char* reason;
  } cases[] = {
      {"evaluate " + preset("p2-base") + " --surface lava", "--surface"},
      {"evaluate " + preset("p2-base") + " --surface " + (dir / "bad.yaml").string(),
       "bad.yaml:3: friction"},
      {"evaluate " + preset("p2-base") + " --voltage 30", "--voltage"},
      {"evaluate " + preset("p2-base") + " --protocol p9", "--protocol"},
      {"evaluate " + preset("p2-base") + " --physics ode",
       "--physics: 'ode' is not bullet or mujoco"},
      {"bench --physics havok", "--physics: 'havok' is not bullet or mujoco"},
      {"evaluate " + preset("p2-base") + " --servo-drive pwm",
       "--servo-drive: 'pwm' is not motor or torque"},
      {"transfer /nonexistent.db", "no such run file"},
      {"evaluate " + preset("p2-base") + " --morphology 99,0", "--morphology"},
      {"evaluate " + preset("p2-base") + " --seed -1", "--seed"},
      {"evaluate /nonexistent.yaml", "no such file"},
      {"evaluate " + preset("p2-base") + " --robot dyret-2017", "--robot: 'dyret-2017'"},
      {"evaluate " + preset("p2-base") + " --robot dyret-2018 --sense-terrain",
       "--sense-terrain: the robot dyret-2018 has no foot force sensors and no terrain camera"},
      {"evaluate " + preset("p2-base") + " --robot dyret-2018 --morphology 40,0", "--morphology"},
      {"evaluate " + (dir / "long-femurs.yaml").string() + " --robot dyret-2018",
       "long-femurs.yaml: morphology: femur extension of leg FL is 40 mm, outside [0, 25] mm "
       "(robot dyret-2018)"},
      {"bench --repeats 0", "--repeats"},
      {"fidelity /nonexistent.yaml", "no such file"},
      {"evaluate " + preset("p2-base") + " --calibration /nonexistent.yaml", "no such file"},
      {"evaluate " + preset("p2-base") + " --robot dyret-2019 --calibration " +
           (dir / "cal-2018.yaml").string(),
       "cal-2018.yaml: robot: fitted on dyret-2018, not on dyret-2019"},
      {"evolve " + experiment + " --out " + (dir / "e.db").string() + " --calibration " +
           (dir / "cal-2018.yaml").string(),
       "cal-2018.yaml: robot: fitted on dyret-2018, not on dyret-2019"},
      {"evolve " + experiment + " --out " + (dir / "e.db").string() +
           " --calibration /nonexistent.yaml",
       "no such file"},
      {"calibrate " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --fit gravity --out " + (dir / "c.yaml").string(),
       "--fit: 'gravity'"},
      {"calibrate " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --out " + (dir / "c.yaml").string() + " --evaluations 0",
       "--evaluations"},
      {"calibrate " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --out " + (dir / "c.yaml").string() + " --surfaces lab-carpet,moon-dust",
       "--surfaces: no cell of the measurements is on 'moon-dust'"},
      {"calibrate " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --out " + (dir / "c.yaml").string() + " --from /nonexistent.yaml",
       "/nonexistent.yaml: no such file"},
      {"calibrate " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --out " + (dir / "c.yaml").string() + " --from " + (dir / "cal-2019.yaml").string(),
       "cal-2019.yaml: robot: fitted on dyret-2019, not on dyret-2018"},
      {"fidelity " + (dir / "bad.yaml").string(), "bad.yaml:2: name: unknown key"},
      {"fidelity " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --seeds 1",
       "--seeds"},
      {"fidelity " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --physics ode",
       "--physics: 'ode' is not bullet or mujoco"},
      {"fidelity " + (test::resources() / "calibration" / "p2-measured.yaml").string() +
           " --physics mujoco --calibration " + (dir / "cal-2018.yaml").string(),
       "--calibration: calibrations are fitted in bullet"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.reason), std::string::npos) << c.args << ": " << run.err;
  }
}

// The measured walks against the second engine: the same table, naming the engine it walked in.
TEST(CliFidelity, WalksTheMeasuredCellsInTheEngineAsked) {
  const auto dir = test::scratchDir("cli-fidelity-physics");
  const std::string gaits = (test::resources() / "gaits").string();
  std::ofstream(dir / "two.yaml")
      << "format: dyret-measurements/1\nrobot: dyret-2018\nprotocol: p4\ncells:\n"
      << "  - {condition: c, label: short, gait: " << gaits << "/p2-base.yaml, morphology: short, "
      << "voltage: 15, surface: lab-carpet, n: 2, mean: 3.2, min: 3.1, max: 3.3}\n"
      << "  - {condition: c, label: tall, gait: " << gaits << "/p2-base.yaml, morphology: tall, "
      << "voltage: 15, surface: lab-carpet, n: 2, mean: 3.1, min: 3.0, max: 3.2}\n";
  const std::string file = (dir / "two.yaml").string();
  const CliRun probe = cli("fidelity " + file + " --physics mujoco --seeds 2 --json");
  if (probe.err.find("this build has no mujoco") != std::string::npos) {
    GTEST_SKIP() << "no MuJoCo in this build";
  }
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  const auto mujoco = nlohmann::json::parse(probe.out);
  EXPECT_EQ(mujoco["physics"], "mujoco");
  ASSERT_EQ(mujoco["cells"].size(), 2U);
  const CliRun run = cli("fidelity " + file + " --seeds 2 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto bullet = nlohmann::json::parse(run.out);
  EXPECT_EQ(bullet["physics"], "bullet");
  EXPECT_NE(bullet["cells"][0]["simulated"]["mean"], mujoco["cells"][0]["simulated"]["mean"]);
}

TEST(CliEvaluate, TheGaitFilesRobotIsWalkedUnlessTold) {
  const CliRun own = cli("evaluate " + preset("p2-base") + " --deterministic");
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_NE(own.out.find("robot              dyret-2018"), std::string::npos) << own.out;
  const CliRun told = cli("evaluate " + preset("p2-base") + " --deterministic --robot dyret-2019");
  ASSERT_EQ(told.exit_code, 0) << told.err;
  EXPECT_NE(told.out.find("robot              dyret-2019"), std::string::npos) << told.out;
  // Different servos, rules and rate: a different walk.
  EXPECT_NE(own.out.substr(own.out.find("speed")), told.out.substr(told.out.find("speed")));
}

}  // namespace
}  // namespace dyret
