#pragma once
// colibri command line: what the options of every command hold once CLI11 has
// parsed them (src/cli/options.cpp defines the options). Values whose unit
// depends on the aircraft (--set, --target) are kept as number + unit text and
// converted once the aircraft is built (src/cli/values.cpp).

#include <string>
#include <vector>

#include "colibri/colibri.hpp"

namespace colibri_cli {

/// `--set NAME=VALUE[UNIT]` or `--target NAME=VALUE[UNIT]` as typed.
struct NamedValue {
  std::string option;  ///< "--set" or "--target"
  std::string text;    ///< the whole argument, for messages
  std::string name;
  double number = 0.0; ///< the value before its unit is applied
  std::string unit;    ///< as typed after the number; empty: the quantity's own unit
};

enum class ProgressMode { kAuto, kAlways, kNever };

struct Args {
  std::string command;  ///< the subcommand given ("trim", ...); empty if none
  std::string help_topic;  ///< `colibri help COMMAND`
  std::string file;     ///< AIRCRAFT (optional for `plugins`)
  std::string out = ".";

  // Trim problem and flight condition (trim, simulate, linearize, info).
  colibri::TrimSpec trim;
  bool condition_given = false;  ///< some flight-condition option was given
  std::vector<NamedValue> sets, targets;
  std::vector<std::string> wind;  ///< --wind N,E,D: three velocities with units
  ProgressMode progress = ProgressMode::kAuto;

  // simulate
  std::vector<colibri::InputSignal> inputs;
  std::vector<std::string> input_files;
  double duration = 10.0;  ///< s
  double rate = 100.0;     ///< Hz
  std::string initial;     ///< simulate from this trim.json instead of a new trim
  double azimuth_step = 10.0 * M_PI / 180.0;
  bool stream = false;     ///< stream the history to a MAT 7.3 file, keep nothing in memory

  // simulate and linearize
  std::vector<std::string> outputs;

  // linearize
  bool effector_inputs = false, bare = false, drop_neutral = false;
  bool multiblade = false, quasi_static_rotors = false;
  std::vector<std::string> drop, quasi_static;
};

}  // namespace colibri_cli
