# Installs the build in BUILD_DIR to WORK_DIR/prefix, builds the plugin of
# examples/battery_plugin out of tree against that prefix (find_package(colibri)
# + colibri_add_plugin, whose manifest writer comes from the package), and runs
# the INSTALLED colibri CLI with COLIBRI_PLUGIN_PATH on the plugin's build
# folder: `colibri plugins` lists the <colibri:battery> kind and the esc_dc_motor
# model from the manifest, and `colibri trim` of two_rotor_stand.urdf with the
# derivative of pack.soc free converges to the closed forms of
# battery_pack.hpp and esc_dc_motor.hpp.
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT ${v})
    message(FATAL_ERROR "battery_plugin_test.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(example "${SOURCE_DIR}/examples/battery_plugin")
set(plugin_build "${WORK_DIR}/build")
set(plugin_lib "${plugin_build}/libcolibri_battery.so")
set(plugin_manifest "${plugin_build}/libcolibri_battery.manifest.json")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
  set(last_error "${err}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

# ---- the plugin, out of tree ------------------------------------------------------
set(cxx_flags "-Wall -Wextra -Werror")
if(SANITIZE)
  string(APPEND cxx_flags " -fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
run("configure examples/battery_plugin" ${CMAKE_COMMAND} -S "${example}" -B "${plugin_build}"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON "-DCMAKE_CXX_FLAGS=${cxx_flags}")
run("build examples/battery_plugin" ${CMAKE_COMMAND} --build "${plugin_build}")
foreach(f "${plugin_lib}" "${plugin_manifest}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "building examples/battery_plugin did not write ${f}")
  endif()
endforeach()
# The manifest the installed writer made: one model, one kind, what plugin.cpp registers.
file(READ "${plugin_manifest}" manifest)
string(JSON kind_element GET "${manifest}" kinds 0 element)
string(JSON model_name GET "${manifest}" models 0 name)
string(JSON capacity_dimension GET "${manifest}" kinds 0 spec params 0 dimension)
if(NOT kind_element STREQUAL "colibri:battery" OR NOT model_name STREQUAL "esc_dc_motor"
   OR NOT capacity_dimension STREQUAL "charge")
  message(FATAL_ERROR "the manifest does not describe the battery plugin:\n${manifest}")
endif()
run("cmake --install the plugin" ${CMAKE_COMMAND} --install "${plugin_build}"
    --prefix "${WORK_DIR}/plugin_prefix")
foreach(f libcolibri_battery.so libcolibri_battery.manifest.json)
  if(NOT EXISTS "${WORK_DIR}/plugin_prefix/lib/colibri/plugins/${f}")
    message(FATAL_ERROR "colibri_install_plugin did not install ${f} to lib/colibri/plugins")
  endif()
endforeach()

# ---- the installed CLI lists and uses it ---------------------------------------------
set(colibri "${prefix}/bin/colibri")
set(with_path ${CMAKE_COMMAND} -E env "COLIBRI_PLUGIN_PATH=${plugin_build}")
run("installed colibri plugins" ${with_path} "${colibri}" plugins)
set(listing "${last_output}")
string(REGEX REPLACE "([][+.*()^$])" "\\\\\\1" plugin_lib_re "${plugin_lib}")
foreach(want "kinds \\(1\\):"
             "<colibri:battery>  \\(battery 1\\.0\\.0, ${plugin_lib_re}\\)"
             "esc_dc_motor  \\(battery 1\\.0\\.0, ${plugin_lib_re}\\)"
             "capacity +\\[C\\] .*\\(required\\)"
             "input: <name>\\.throttle \\[-\\] in \\[0, 1\\]")
  if(NOT listing MATCHES "${want}")
    message(FATAL_ERROR "colibri plugins lacks '${want}':\n${listing}")
  endif()
endforeach()
if(listing MATCHES "could not use")
  message(FATAL_ERROR "colibri plugins reports libraries it could not use:\n${listing}")
endif()

run("installed colibri trim" ${with_path} "${colibri}" trim "${example}/two_rotor_stand.urdf"
    --target rotor1.rpm=2500 --target rotor2.rpm=2200 --free-derivative pack.soc
    --out "${WORK_DIR}/trim")
set(text "${last_output}")
if(NOT text MATCHES "trim converged")
  message(FATAL_ERROR "the trim of the two-rotor stand did not converge:\n${text}\n${last_error}")
endif()
file(READ "${WORK_DIR}/trim/trim.json" json)
string(JSON converged GET "${json}" converged)
if(NOT converged STREQUAL "ON")
  message(FATAL_ERROR "trim.json has \"converged\": ${converged}")
endif()

# A decimal as written in the JSON file (possibly with an exponent) as an
# integer number of 10^-digits units, exactly (the digits beyond are cut).
function(to_units var value digits)
  if(NOT value MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?([eE]([-+]?[0-9]+))?$")
    message(FATAL_ERROR "trim.json: '${value}' (${var}) is not a number")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  set(frac "${CMAKE_MATCH_4}")
  set(exp 0)
  if(CMAKE_MATCH_6)
    set(exp "${CMAKE_MATCH_6}")
  endif()
  math(EXPR shift "${digits} + ${exp}")  # places the point moves right
  set(all "${whole}${frac}")
  string(LENGTH "${whole}" point)
  math(EXPR point "${point} + ${shift}")  # where the point lands in `all`
  if(point LESS_EQUAL 0)
    set(result 0)
  else()
    string(LENGTH "${all}" n)
    while(n LESS point)
      string(APPEND all "0")
      math(EXPR n "${n} + 1")
    endwhile()
    string(SUBSTRING "${all}" 0 ${point} result)
    # Leading zeros off, one at a time (REGEX REPLACE would match ^ again
    # after each replacement).
    string(LENGTH "${result}" n)
    string(SUBSTRING "${result}" 0 1 first)
    while(n GREATER 1 AND first STREQUAL "0")
      string(SUBSTRING "${result}" 1 -1 result)
      string(LENGTH "${result}" n)
      string(SUBSTRING "${result}" 0 1 first)
    endwhile()
  endif()
  math(EXPR result "${sign}${result}")
  set(${var} ${result} PARENT_SCOPE)
endfunction()
function(expect_near what a b tol)  # integers; |a - b| <= tol
  math(EXPR d "${a} - ${b}")
  if(d LESS 0)
    math(EXPR d "-(${d})")
  endif()
  if(d GREATER tol)
    message(FATAL_ERROR "${what}: ${a} vs ${b} (tolerance ${tol})\n${text}")
  endif()
endfunction()

# Micro-units (1e-6) for the states and inputs, nano-units (1e-9) for the
# small discharge rate.
foreach(k 1 2)
  string(JSON d${k} GET "${json}" inputs motor${k}.throttle)
  string(JSON i${k} GET "${json}" states motor${k}.current)
  string(JSON v${k} GET "${json}" states motor${k}.supply_voltage)
  to_units(d${k}_u "${d${k}}" 6)
  to_units(i${k}_u "${i${k}}" 6)
  to_units(v${k}_u "${v${k}}" 6)
endforeach()
string(JSON v GET "${json}" states pack.voltage)
string(JSON soc GET "${json}" states pack.soc)
string(JSON soc_dot GET "${json}" free_derivatives pack.soc)
to_units(v_u "${v}" 6)
to_units(soc_u "${soc}" 6)
to_units(soc_dot_n "${soc_dot}" 9)
# The bus current (4): I_bus = d1 i1 + d2 i2 [micro-amperes].
math(EXPR bus_u "(${d1_u} * ${i1_u} + ${d2_u} * ${i2_u}) / 1000000")
# soc is held at its initial value, 0.9 (the description's state_of_charge).
expect_near("pack.soc held at its initial value" ${soc_u} 900000 0)
# (3): Q d(soc)/dt = -I_bus with Q = 5 A h = 18000 C: in nano-amperes, to 1e-4 A
# (the discharge rate is read to 1e-9 /s: 18000 * 1e-9 = 1.8e-5 A; the
# throttles and currents to 1e-6: about 2e-5 A in I_bus; the trim itself
# leaves 5e-8 A, its tolerance 1e-8 on the row's scale, the 1C current 5 A).
math(EXPR q_soc_n "18000 * ${soc_dot_n}")
math(EXPR bus_n "-(${bus_u} * 1000)")
expect_near("Q d(soc)/dt vs -I_bus [nA]" ${q_soc_n} ${bus_n} 100000)
# (1), (2): V = V_oc(0.9) - R_int I_bus = 13.2 + 3.6 * 0.9 - 0.02 I_bus = 16.44 V - 0.02 I_bus,
# to 10 uV (V read to 1 uV, 0.02 x the 2e-5 A of I_bus, the trim's 1.7e-7 V).
math(EXPR v_model "16440000 - ${bus_u} / 50")
expect_near("V vs V_oc - R_int I_bus [uV]" ${v_u} ${v_model} 10)
# Each ESC's supply is the bus voltage.
expect_near("motor1 supply vs bus voltage [uV]" ${v1_u} ${v_u} 1)
expect_near("motor2 supply vs bus voltage [uV]" ${v2_u} ${v_u} 1)
# Each motor's current from its row: R_m i = d V - K_e Omega with the steady
# torque balance K_e i = Q_A, K_e = 5.263 V/krpm = 5.263 * 30/(1000 pi) =
# 0.0502579 V s/rad, written 0.050258 (5.2e-8 off: 1 uN m at 17 A, 14 uV at
# 262 rad/s), R_m = 0.05 ohm; the values are read to 1e-6, the trim leaves 1e-7.
string(JSON omega1 GET "${json}" rotors 0 omega)
string(JSON torque1 GET "${json}" rotors 0 torque)
to_units(omega1_u "${omega1}" 6)
to_units(torque1_u "${torque1}" 6)
math(EXPR ke_i1 "50258 * ${i1_u} / 1000000")
expect_near("motor1: K_e i vs the rotor's torque Q_A [uN m]" ${ke_i1} ${torque1_u} 10)
math(EXPR row1 "(${d1_u} * ${v_u} / 1000000) - 50258 * ${omega1_u} / 1000000 - 50000 * ${i1_u} / 1000000")
expect_near("motor1: throttle V - K_e Omega - R_m i [uV]" ${row1} 0 50)
message(STATUS "the installed colibri trimmed the two-rotor stand with the out-of-tree battery: "
               "throttles ${d1}, ${d2}; currents ${i1}, ${i2} A; bus ${v} V; d(soc)/dt ${soc_dot} /s")
