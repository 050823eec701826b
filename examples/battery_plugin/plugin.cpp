// The plugin's registration: one library, libcolibri_battery.so, with a
// propulsion model (esc_dc_motor) and a component kind (<colibri:battery>).
// COLIBRI_PLUGIN defines the library's only exported symbol; the build writes
// its declarative manifest, libcolibri_battery.manifest.json, beside it.

#include <colibri/plugin/register_plugin.hpp>

#include "battery_pack.hpp"
#include "esc_dc_motor.hpp"

COLIBRI_PLUGIN("battery", "1.0.0",
               COLIBRI_PLUGIN_MODEL(battery_example::EscDcMotor, "esc_dc_motor",
                                    "DC motor behind an ideal ESC fed by a supply voltage "
                                    "(a battery's bus)"),
               COLIBRI_PLUGIN_KIND(battery_example::BatteryKind, "colibri:battery", "",
                                   "battery with state of charge feeding the motors' ESCs"))
