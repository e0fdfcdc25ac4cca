#pragma once
/// @file refly_cli.hpp
/// @brief The command-line options of a closed-loop re-flight, shared by tma-refly (one
/// window) and tma-study (a day's windows): data set, airport file, solver and its
/// overrides, types, runways, grace and targets. The window itself (--from/--to) is each
/// tool's own: tma-refly requires it, tma-study chooses its windows.
#include <CLI/CLI.hpp>

#include <string>

#include "refly_run.hpp"

namespace tma::refly {

class ReflyCli {
 public:
  ReflyCli(CLI::App& app, ReflyOptions& options);
  /// After CLI::App::parse: converts what was given as text. Returns an error naming the
  /// option and what it allows, or "".
  std::string finish();

 private:
  ReflyOptions& o_;
  std::string format_ = "sfo-swim";
};

} // namespace tma::refly
