// The dyret-cli subcommands; each registers itself on the application.
#pragma once

namespace CLI {
class App;
}

namespace dyret {
struct RunReport;
}

namespace dyret::cli {

/// Draws a run's fronts and hypervolume to FILE.svg (always) or FILE.png (with the GUI build).
/// @throws ConfigError for another extension, or PNG without the GUI build.
void writeRunPlot(const RunReport& report, const std::string& path);

void registerModelCommand(CLI::App& app);
void registerIkCommand(CLI::App& app);
void registerGaitCommands(CLI::App& app);
void registerEvaluateCommand(CLI::App& app);
void registerBenchCommand(CLI::App& app);
void registerFidelityCommand(CLI::App& app);
void registerCalibrateCommand(CLI::App& app);
void registerRunCommands(CLI::App& app);
void registerCampaignCommands(CLI::App& app);
/// terrain baseline, terrain model, terrain adapt, terrain compare (P6).
void registerTerrainCommands(CLI::App& app);
/// terrain adapt, terrain compare: on the `terrain` subcommand.
void registerTerrainAdaptation(CLI::App& terrain);
void registerStatisticsCommands(CLI::App& app);
void registerRobotEmulatorCommand(CLI::App& app);

}  // namespace dyret::cli
