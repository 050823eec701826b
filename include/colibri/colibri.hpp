#pragma once
/// @file
/// Umbrella header: the whole public API of colibri.

#include "colibri/blocks/disk_rotor.hpp"
#include "colibri/blocks/mixer.hpp"
#include "colibri/blocks/rigid_body.hpp"
#include "colibri/blocks/rotor_common.hpp"
#include "colibri/blocks/sas.hpp"
#include "colibri/core/aircraft.hpp"
#include "colibri/core/block.hpp"
#include "colibri/core/environment.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"
#include "colibri/core/types.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/description/units.hpp"
#include "colibri/io/results.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/propulsion/propulsion_model.hpp"
#include "colibri/solvers/input_signal.hpp"
#include "colibri/solvers/linearize.hpp"
#include "colibri/solvers/simulate.hpp"
#include "colibri/solvers/trim.hpp"
