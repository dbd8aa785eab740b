// terrain baseline and terrain model through the real dyret-cli: bad input (a baseline walked
// end to end is in terrain_commands_slow_test.cpp).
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

}  // namespace
}  // namespace dyret
