// The dyret-cli subcommands; each registers itself on the application.
#pragma once

namespace CLI {
class App;
}

namespace dyret::cli {

void registerModelCommand(CLI::App& app);
void registerIkCommand(CLI::App& app);
void registerGaitCommands(CLI::App& app);
void registerEvaluateCommand(CLI::App& app);
void registerBenchCommand(CLI::App& app);

}  // namespace dyret::cli
