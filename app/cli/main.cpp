// dyret-cli: the workbench without a window. Exit 0 ok, 2 bad input (one line naming the file,
// line or field), 1 internal error.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/cli/commands.h"
#include "engine/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"DyRET Workbench, headless: robot model, kinematics, gaits", "dyret-cli"};
  app.set_version_flag("--version", std::string("dyret-cli ") + DYRET_VERSION);
  app.require_subcommand(1);
  dyret::cli::registerModelCommand(app);
  dyret::cli::registerIkCommand(app);
  dyret::cli::registerGaitCommands(app);
  dyret::cli::registerEvaluateCommand(app);
  dyret::cli::registerBenchCommand(app);
  dyret::cli::registerFidelityCommand(app);
  dyret::cli::registerCalibrateCommand(app);
  dyret::cli::registerRunCommands(app);
  dyret::cli::registerCampaignCommands(app);
  dyret::cli::registerTerrainCommands(app);
  dyret::cli::registerStatisticsCommands(app);
  dyret::cli::registerRobotEmulatorCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dyret-cli: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const dyret::Error& e) {
    std::cerr << "dyret-cli: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dyret-cli: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
