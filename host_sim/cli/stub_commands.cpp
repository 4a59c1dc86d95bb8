// Subcommands of the interface that this build does not provide yet.
#include "host_sim/cli/commands.hpp"

namespace rocket::sim::cli {

void not_implemented(const std::string& subcommand) {
  throw CommandError(kExitNotImplemented, "rocketsim " + subcommand + ": not implemented yet");
}

}  // namespace rocket::sim::cli
