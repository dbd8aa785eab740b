// engine/core: value types, errors and small utilities shared by every engine module.
// Depends on the standard library only.
#pragma once

#include <stdexcept>
#include <string>

namespace dyret {

/// Base of every error the engine reports for bad input at a boundary (a file, a config, a
/// command-line value, bytes from a device). The message is one line, ready to show a user, and
/// names the file, line or field at fault.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A gait file, experiment config or command-line value is malformed or out of range.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// A robot description (URDF) cannot be loaded or is not a DyRET-style quadruped.
class ModelError : public Error {
 public:
  using Error::Error;
};

/// A device link misbehaved (timeouts, corrupt frames, error bits).
class HardwareError : public Error {
 public:
  using Error::Error;
};

/// An evaluation was stopped at once (the operator, the emergency stop): the run stops there,
/// the individual in flight stays unevaluated, and resuming evaluates it again.
class EvaluationStopped : public Error {
 public:
  using Error::Error;
};

/// A run database is corrupt, foreign or of a newer schema.
class StoreError : public Error {
 public:
  using Error::Error;
};

}  // namespace dyret
