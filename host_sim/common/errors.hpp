// Host error types that the command line maps to exit codes (docs/cli.md).
#pragma once

#include <stdexcept>

namespace rocket::sim {

// A valid choice (controller, plant, subcommand) that this build does not provide yet.
class NotImplementedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A name that is not a valid choice at all (unknown controller, plant, ...).
class UnknownChoiceError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace rocket::sim
