// terrain baseline, model, adapt and compare through the real dyret-cli: bad input (a baseline
// walked end to end, adapted on and compared is in terrain_commands_slow_test.cpp).
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

using test::cli;
using test::CliRun;

TEST(CliTerrain, BadInputIsNamedAndExits2WithoutWriting) {
  const auto dir = test::scratchDir("cli-terrain-bad");
  std::ofstream(dir / "text.db") << "not a database\n";
  const std::string out = " --out " + (dir / "never.db").string();
  const struct {
    std::string arguments;
    std::string says;
  } cases[] = {
      {"terrain baseline lava" + out, "surfaces: 'lava' is neither a surface"},
      {"terrain baseline concrete,," + out, "surfaces: '' is neither a surface"},
      {"terrain baseline concrete --grid 4x4" + out, "--grid: '4x4'"},
      {"terrain baseline concrete --seeds 0" + out, "--seeds"},
      {"terrain baseline concrete --threads 0" + out, "--threads"},
      {"terrain baseline concrete --protocol p9" + out, "--protocol: 'p9'"},
      {"terrain baseline concrete --robot dyret-2018" + out, "do not reach the grid"},
      {"terrain baseline concrete --robot nowhere.yaml" + out, "--robot"},
      {"terrain baseline concrete --out " + (dir / "text.db").string(), "not a terrain baseline"},
      {"terrain model " + (dir / "none.db").string(), "none.db: no such baseline file"},
      {"terrain model " + (dir / "text.db").string(), "text.db: not a terrain baseline"},
      {"terrain model " + (dir / "text.db").string() + " --query 20", "--query: '20'"},
      {"terrain model " + (dir / "text.db").string() + " --query 20,x", "--query: '20,x'"},
      {"terrain model " + (dir / "text.db").string() + " --query -1,90", "--query: '-1,90'"},
      {"terrain model " + (dir / "text.db").string() + " --query nan,90", "--query: 'nan,90'"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.err;
    EXPECT_NE(run.err.find(c.says), std::string::npos) << c.arguments << "\n" << run.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "never.db"));
  EXPECT_EQ(test::slurp(dir / "text.db"), "not a database\n");
}

TEST(CliTerrain, BadAdaptationInputIsNamedAndExits2) {
  const auto dir = test::scratchDir("cli-terrain-adapt-bad");
  std::ofstream(dir / "text.db") << "not a database\n";
  std::ofstream(dir / "bad.yaml") << "format: dyret-course/1\nname: bad\nstrips:\n"
                                     "  - {surface: sand, length_m: -2}\n";
  const std::string text_db = " --model " + (dir / "text.db").string();
  const std::string gait = test::gaitPreset("p2-base").string();
  const struct {
    std::string arguments;
    std::string says;
  } cases[] = {
      {"terrain adapt moon" + text_db, "course: 'moon' is neither a bundled course (mixed"},
      {"terrain adapt " + (dir / "bad.yaml").string() + text_db,
       "bad.yaml:4: strips.length_m: -2 is outside"},
      {"terrain adapt mixed" + text_db, "text.db: not a terrain baseline"},
      {"terrain adapt mixed --model " + (dir / "none.db").string(), "no such baseline file"},
      {"terrain adapt mixed --policy lazy" + text_db, "--policy: 'lazy'"},
      {"terrain adapt mixed --start 10,20" + text_db, "--start: '10,20' is not FEMUR,TIBIA"},
      {"terrain adapt mixed --start 25" + text_db, "--start: '25'"},
      {"terrain adapt mixed --start 25,x" + text_db, "--start: '25,x'"},
      {"terrain adapt mixed --seed 0" + text_db, "--seed"},
      {"terrain adapt mixed --max-iterations 0" + text_db, "--max-iterations"},
      {"terrain compare mixed,moon" + text_db, "courses: 'moon'"},
      {"terrain compare mixed --seeds 1" + text_db, "--seeds"},
      {"terrain compare mixed --threads 0" + text_db, "--threads"},
      {"terrain compare mixed" + text_db, "text.db: not a terrain baseline"},
      {"terrain adapt mixed --out /nonexistent/run.json" + text_db,
       "--out: /nonexistent/run.json: no such folder"},
      {"terrain compare mixed --out /nonexistent/c.json" + text_db,
       "--out: /nonexistent/c.json: no such folder"},
      {"evaluate " + gait + " --course moon", "--course: 'moon'"},
      {"evaluate " + gait + " --course mixed --course-start 1e9", "--course-start"},
  };
  for (const auto& c : cases) {
    const CliRun run = cli(c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.err;
    EXPECT_NE(run.err.find(c.says), std::string::npos) << c.arguments << "\n" << run.err;
  }
}

}  // namespace
}  // namespace dyret
