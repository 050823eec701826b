#pragma once
// colibri command line: every command and option, defined once with CLI11;
// the definitions give the parser, `--help` of each command and the errors.

#include <CLI/CLI.hpp>

#include <string>

#include "args.hpp"

namespace colibri_cli {

/// Defines the commands (trim, simulate, linearize, info, plugins) and their
/// options on `app`, storing what is parsed in `a`. `a` must outlive `app`.
void DefineCommands(CLI::App& app, Args& a);

/// The message for a command line CLI11 refused: "colibri trim: unknown option
/// '--bogus' (see 'colibri trim --help')".
std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& e);

}  // namespace colibri_cli
