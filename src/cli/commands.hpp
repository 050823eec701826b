#pragma once
// colibri command line: the commands, run on the parsed options.

#include <string>

#include "args.hpp"
#include "colibri/colibri.hpp"

namespace colibri_cli {

/// Runs a.command (trim, simulate, linearize, info, plugins). Returns the exit
/// status; throws UsageError for names or values the aircraft refuses (exit
/// 2) and colibri errors for everything else (exit 1).
int Run(Args& a);

/// The operating point stored in a trim.json (simulate --initial).
colibri::OperatingPoint ReadInitial(const colibri::Aircraft& ac, const std::string& path,
                                    const std::vector<std::string>& allow_missing);

}  // namespace colibri_cli
