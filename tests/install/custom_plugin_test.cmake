# Installs the build in BUILD_DIR to WORK_DIR/prefix, builds the propulsion plugin
# of examples/custom_motor_plugin out of tree against that prefix
# (find_package(colibri) + colibri_add_plugin), and runs the INSTALLED colibri CLI
# with COLIBRI_PLUGIN_PATH on the plugin's build folder: `colibri plugins` lists the
# model and `colibri trim` of the stand that uses it converges at 2500 rpm. Also
# checks that the installed and the build-tree colibri each see only their own
# plugins (nothing of the other tree, no folder compiled in: CONFIGURED_PREFIX is
# the build's CMAKE_INSTALL_PREFIX), and that a description's folder provides the
# models the description names and nothing else.
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR CONFIGURED_PREFIX)
  if(NOT ${v})
    message(FATAL_ERROR "custom_plugin_test.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(example "${SOURCE_DIR}/examples/custom_motor_plugin")
set(plugin_build "${WORK_DIR}/build")
set(plugin_lib "${plugin_build}/libcolibri_esc_brushless_motor.so")
set(plugin_manifest "${plugin_build}/libcolibri_esc_brushless_motor.manifest.json")

# run(<what> [EXPECT_FAIL] <command...>): last_output and last_error hold stdout
# and stderr; the command must succeed (or, with EXPECT_FAIL, must fail).
function(run what)
  set(expect_fail OFF)
  set(cmd ${ARGN})
  list(GET cmd 0 first)
  if(first STREQUAL "EXPECT_FAIL")
    set(expect_fail ON)
    list(REMOVE_AT cmd 0)
  endif()
  execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_fail AND rc EQUAL 0)
    message(FATAL_ERROR "${what} succeeded but should have failed:\n${out}\n${err}")
  elseif(NOT expect_fail AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
  set(last_error "${err}" PARENT_SCOPE)
endfunction()

# ---- the installed package ----------------------------------------------------
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f bin/colibri
          lib/cmake/colibri/colibriConfig.cmake
          lib/cmake/colibri/colibriPluginHelpers.cmake
          lib/colibri/plugins/libcolibri_malpica_dc_motor.so
          lib/colibri/plugins/libcolibri_malpica_dc_motor.manifest.json
          bin/colibri-plugin-manifest
          include/colibri/plugin/register_plugin.hpp
          include/colibri/plugin/plugin_manifest.hpp
          include/colibri/testing/block_harness.hpp)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the installed tree lacks ${f}")
  endif()
endforeach()

# ---- the plugin, out of tree, against the installed package -------------------
# Warnings are errors for the example too; sanitized builds sanitize the plugin.
set(cxx_flags "-Wall -Wextra -Werror")
if(SANITIZE)
  string(APPEND cxx_flags " -fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
run("configure examples/custom_motor_plugin" ${CMAKE_COMMAND} -S "${example}" -B "${plugin_build}"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON "-DCMAKE_CXX_FLAGS=${cxx_flags}")
# The colibri it found must be the scratch install, not the build tree or /usr/local.
file(STRINGS "${plugin_build}/CMakeCache.txt" colibri_dir REGEX "^colibri_DIR:")
string(REGEX REPLACE "^colibri_DIR:[A-Z]+=" "" colibri_dir "${colibri_dir}")
file(REAL_PATH "${colibri_dir}" colibri_dir)
file(REAL_PATH "${prefix}/lib/cmake/colibri" expected_dir)
if(NOT colibri_dir STREQUAL expected_dir)
  message(FATAL_ERROR "find_package(colibri) found '${colibri_dir}', not the scratch install '${expected_dir}'")
endif()
run("build examples/custom_motor_plugin" ${CMAKE_COMMAND} --build "${plugin_build}")
if(NOT EXISTS "${plugin_lib}")
  message(FATAL_ERROR "colibri_add_plugin did not write ${plugin_lib}")
endif()
# The declarative manifest, written after the link by the installed
# colibri-plugin-manifest (colibri::plugin_manifest from the package).
if(NOT EXISTS "${plugin_manifest}")
  message(FATAL_ERROR "colibri_add_plugin did not write the manifest ${plugin_manifest}")
endif()
file(READ "${plugin_manifest}" manifest_json)
string(JSON manifest_model GET "${manifest_json}" models 0 name)
string(JSON manifest_abi GET "${manifest_json}" stamp abi_version)
if(NOT manifest_model STREQUAL "esc_brushless_motor" OR NOT manifest_abi EQUAL 4)
  message(FATAL_ERROR "the manifest does not describe the plugin (model '${manifest_model}', "
                      "ABI ${manifest_abi}):\n${manifest_json}")
endif()
# Only the manifest entry is exported (CXX_VISIBILITY_PRESET hidden).
find_program(NM nm)
if(NM)
  run("nm -D" ${NM} -D --defined-only "${plugin_lib}")
  if(NOT last_output MATCHES "colibri_plugin_manifest_v1")
    message(FATAL_ERROR "the plugin does not export colibri_plugin_manifest_v1:\n${last_output}")
  endif()
  if(last_output MATCHES "EscBrushlessMotor")
    message(FATAL_ERROR "the plugin exports its model class's symbols:\n${last_output}")
  endif()
endif()
# Its install rule puts it in <prefix>/lib/colibri/plugins.
run("cmake --install the plugin" ${CMAKE_COMMAND} --install "${plugin_build}"
    --prefix "${WORK_DIR}/plugin_prefix")
foreach(f libcolibri_esc_brushless_motor.so libcolibri_esc_brushless_motor.manifest.json)
  if(NOT EXISTS "${WORK_DIR}/plugin_prefix/lib/colibri/plugins/${f}")
    message(FATAL_ERROR "the plugin's install rule (colibri_install_plugin) did not install ${f} "
                        "to lib/colibri/plugins")
  endif()
endforeach()

# ---- the installed CLI finds and uses it --------------------------------------
set(colibri "${prefix}/bin/colibri")
set(with_path ${CMAKE_COMMAND} -E env "COLIBRI_PLUGIN_PATH=${plugin_build}")
set(without_path ${CMAKE_COMMAND} -E env --unset=COLIBRI_PLUGIN_PATH)
set(urdf "${example}/stand_with_custom_motor.urdf")

run("installed colibri plugins" ${with_path} "${colibri}" plugins)
set(listing "${last_output}")
string(REGEX REPLACE "([][+.*()^$])" "\\\\\\1" plugin_lib_re "${plugin_lib}")
if(NOT listing MATCHES "esc_brushless_motor  \\(esc_brushless_motor 1\\.0\\.0, ${plugin_lib_re}\\)")
  message(FATAL_ERROR "colibri plugins does not list esc_brushless_motor from ${plugin_lib}:\n${listing}")
endif()
foreach(p "Ke +\\[V\\*s/rad\\] .*\\(required\\)" "Rm +\\[ohm\\] .*\\(required\\)" "tau +\\[s\\] " "J +\\[kg\\*m\\^2\\] ")
  if(NOT listing MATCHES "${p}")
    message(FATAL_ERROR "colibri plugins does not list the parameter '${p}':\n${listing}")
  endif()
endforeach()
if(NOT listing MATCHES "  malpica_dc_motor  \\(")
  message(FATAL_ERROR "the installed colibri does not find the shipped malpica_dc_motor:\n${listing}")
endif()
if(listing MATCHES "could not use")
  message(FATAL_ERROR "colibri plugins reports libraries it could not use:\n${listing}")
endif()
# The installed colibri finds the plugin folder next to its own library
# (<prefix>/lib/colibri/plugins), wherever --install put it, and loads the
# shipped plugin from there rather than from the build tree.
# (Any version of it: what is checked here is where it was loaded from.)
string(REGEX MATCH "malpica_dc_motor [0-9]+\\.[0-9]+\\.[0-9]+, ([^)]*)\\)" _ "${listing}")
message(STATUS "installed colibri loads malpica_dc_motor from ${CMAKE_MATCH_1}")
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${CMAKE_MATCH_1}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "the installed colibri loaded malpica_dc_motor from '${CMAKE_MATCH_1}', "
                      "not from its own prefix ${real_prefix}:\n${listing}")
endif()

# ---- each tree sees its own plugins and nothing else ---------------------------
# The plugin search path is COLIBRI_PLUGIN_PATH, the folder next to the running
# libcolibri, and a description's folder: nothing fixed at configure time. So
# without COLIBRI_PLUGIN_PATH the installed tool lists only the plugins of its
# prefix, the build-tree tool only those of the build tree, each model once, and
# neither library has the other's plugin folder compiled in.
file(REAL_PATH "${BUILD_DIR}" real_build)
function(expect_only_own_plugins what listing own other)
  string(REGEX MATCHALL "\\(malpica_dc_motor [0-9.]+, [^)]*\\)" malpica "${listing}")
  list(LENGTH malpica n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "${what} lists malpica_dc_motor ${n} times, not once:\n${listing}")
  endif()
  string(REGEX MATCHALL "\\[next to libcolibri\\]" next "${listing}")
  list(LENGTH next n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "${what} searches ${n} folders next to libcolibri, not one:\n${listing}")
  endif()
  string(FIND "${listing}" "${own}/lib/colibri/plugins  [next to libcolibri]" at)
  if(at LESS 0)
    message(FATAL_ERROR "${what} does not search ${own}/lib/colibri/plugins:\n${listing}")
  endif()
  # (The scratch prefix lies inside the build tree: compare the lib folders.)
  string(FIND "${listing}" "${other}/lib/" at)
  if(NOT at LESS 0)
    message(FATAL_ERROR "${what} sees something of ${other}/lib:\n${listing}")
  endif()
  if(listing MATCHES "COLIBRI_PLUGIN_PATH\\]|warning:|error:")
    message(FATAL_ERROR "${what} reports path folders or duplicates:\n${listing}")
  endif()
endfunction()
run("installed colibri plugins, no COLIBRI_PLUGIN_PATH" ${without_path} "${colibri}" plugins)
expect_only_own_plugins("the installed colibri" "${last_output}" "${real_prefix}" "${real_build}")
run("build-tree colibri plugins, no COLIBRI_PLUGIN_PATH" ${without_path} "${BUILD_DIR}/bin/colibri" plugins)
expect_only_own_plugins("the build-tree colibri" "${last_output}" "${real_build}" "${real_prefix}")
# No plugin folder is compiled in: not the build's, not the configured install
# prefix's (the old COLIBRI_PLUGIN_BUILD_DIR / COLIBRI_PLUGIN_INSTALL_DIR).
file(GLOB installed_lib "${prefix}/lib/libcolibri.so.*.*.*")
file(GLOB build_lib "${BUILD_DIR}/lib/libcolibri.so.*.*.*")
foreach(f ${installed_lib} ${build_lib} "${prefix}/bin/colibri")
  foreach(dir "${BUILD_DIR}/lib/colibri/plugins" "${real_build}/lib/colibri/plugins"
              "${CONFIGURED_PREFIX}/lib/colibri/plugins")
    file(STRINGS "${f}" hits LIMIT_COUNT 1 REGEX "${dir}")
    if(hits)
      message(FATAL_ERROR "${f} has the folder '${dir}' compiled in: ${hits}")
    endif()
  endforeach()
endforeach()

# ---- a description's folder, for the models it names ----------------------------
# The stand and the plugin (library and manifest) copied into one folder, with a
# copy of the shipped malpica plugin (which the stand does not name) beside them: the installed
# colibri finds esc_brushless_motor there without COLIBRI_PLUGIN_PATH and ignores
# the malpica copy (no conflict with its own).
set(beside "${WORK_DIR}/beside")
file(MAKE_DIRECTORY "${beside}")
file(COPY "${example}/stand_with_custom_motor.urdf" "${plugin_lib}" "${plugin_manifest}"
          "${prefix}/lib/colibri/plugins/libcolibri_malpica_dc_motor.so"
          "${prefix}/lib/colibri/plugins/libcolibri_malpica_dc_motor.manifest.json"
          DESTINATION "${beside}")
run("installed colibri plugins of the copied stand" ${without_path} "${colibri}" plugins
    "${beside}/stand_with_custom_motor.urdf")
set(listing "${last_output}")
foreach(want "only for the models it names: esc_brushless_motor\\]"
             "esc_brushless_motor  \\(esc_brushless_motor 1\\.0\\.0, [^)]*beside/libcolibri_esc_brushless_motor\\.so\\)"
             "found: the description's folder"
             "ignored: [^\n]*beside/libcolibri_malpica_dc_motor\\.so")
  if(NOT listing MATCHES "${want}")
    message(FATAL_ERROR "colibri plugins of the copied stand lacks '${want}':\n${listing}")
  endif()
endforeach()
if(listing MATCHES "error:|CONFLICT")
  message(FATAL_ERROR "the ignored malpica copy conflicts:\n${listing}")
endif()
run("installed colibri trim of the copied stand" ${without_path} "${colibri}" trim
    "${beside}/stand_with_custom_motor.urdf" --target rotor1.rpm=2500 --out "${WORK_DIR}/beside_trim")
if(NOT last_output MATCHES "trim converged")
  message(FATAL_ERROR "the stand beside its plugin did not trim:\n${last_output}\n${last_error}")
endif()

# Without COLIBRI_PLUGIN_PATH the model is not found, and the error says where it looked.
run("installed colibri plugins without COLIBRI_PLUGIN_PATH" ${without_path} "${colibri}" plugins)
if(last_output MATCHES "esc_brushless_motor")
  message(FATAL_ERROR "esc_brushless_motor was found without COLIBRI_PLUGIN_PATH:\n${last_output}")
endif()
run("trim without the plugin" EXPECT_FAIL ${without_path} "${colibri}" trim "${urdf}"
    --target rotor1.rpm=2500 --out "${WORK_DIR}/no_plugin")
if(NOT last_error MATCHES "no plugin provides the propulsion model 'esc_brushless_motor'; looked in:.*COLIBRI_PLUGIN_PATH")
  message(FATAL_ERROR "a missing plugin gave an unhelpful error:\n${last_output}\n${last_error}")
endif()

run("installed colibri trim" ${with_path} "${colibri}" trim "${urdf}"
    --target rotor1.rpm=2500 --out "${WORK_DIR}/trim")
set(text "${last_output}")
if(NOT text MATCHES "trim converged")
  message(FATAL_ERROR "the trim of the stand with the custom motor did not converge:\n${text}")
endif()
if(NOT text MATCHES "rotor1 +[0-9.]+ +2500\\.0 ")
  message(FATAL_ERROR "the trim did not reach 2500 rpm:\n${text}")
endif()
set(json_file "${WORK_DIR}/trim/trim.json")
if(NOT EXISTS "${json_file}")
  message(FATAL_ERROR "the trim wrote no ${json_file}")
endif()
file(READ "${json_file}" json)
string(JSON converged GET "${json}" converged)
if(NOT converged STREQUAL "ON")  # string(JSON) gives JSON true as ON
  message(FATAL_ERROR "trim.json has \"converged\": ${converged}")
endif()
string(JSON rpm GET "${json}" rotors 0 rpm)
string(JSON omega GET "${json}" rotors 0 omega)
string(JSON torque GET "${json}" rotors 0 torque)
string(JSON u GET "${json}" inputs motor1.voltage)
string(JSON v GET "${json}" states motor1.esc_voltage)
string(JSON model GET "${json}" motors 0 model)
string(JSON current GET "${json}" motors 0 current)
if(NOT model STREQUAL "esc_brushless_motor")
  message(FATAL_ERROR "trim.json's motor is a '${model}', not esc_brushless_motor")
endif()
# The physics of the model, checked on the trimmed numbers: a steady ESC passes
# the command (v = u), the motor torque balances the rotor's (Ke i = Q_A), and
# u = Ke Omega + Rm Q_A / Ke, with Ke = 5.263 V/krpm = 0.0502579 V*s/rad and
# Rm = 0.05 ohm from the URDF. math(EXPR) is integer-only: the numbers are
# converted to integer micro-units (they are plain decimals of order 1e-3..1e4).
function(to_micro var value)
  if(NOT value MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "trim.json: '${value}' (${var}) is not a plain decimal")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  # (math(EXPR) reads leading zeros as decimal; a REGEX REPLACE of them would
  # match ^ again after each replacement and eat inner zeros: 050258 -> 5258.)
  string(SUBSTRING "${CMAKE_MATCH_4}000000" 0 6 frac)
  math(EXPR micro "${sign}(${whole} * 1000000 + ${frac})")
  set(${var} ${micro} PARENT_SCOPE)
endfunction()
function(expect_near what a b tol)  # integers; |a - b| <= tol
  math(EXPR d "${a} - ${b}")
  if(d LESS 0)
    math(EXPR d "-(${d})")
  endif()
  if(d GREATER tol)
    message(FATAL_ERROR "${what}: ${a} vs ${b} micro-units (tolerance ${tol})\n${text}")
  endif()
endfunction()
foreach(x rpm omega torque u v current)
  to_micro(${x}_u "${${x}}")
endforeach()
set(ke_u 50258)   # 0.050258 V*s/rad
set(rm_u 50000)   # 0.05 ohm
expect_near("rotor1 rpm" ${rpm_u} 2500000000 1000)
expect_near("ESC voltage v vs command u (steady ESC)" ${v_u} ${u_u} 100)
math(EXPR ke_i "${ke_u} * ${current_u} / 1000000")
expect_near("motor torque Ke i vs rotor torque Q_A" ${ke_i} ${torque_u} 200)
math(EXPR u_model "${ke_u} * ${omega_u} / 1000000 + ${rm_u} * ${torque_u} / ${ke_u}")
expect_near("command u vs Ke Omega + Rm Q_A / Ke" ${u_model} ${u_u} 1000)
if(torque_u LESS 100000 OR u_u LESS 10000000 OR u_u GREATER 20000000)
  message(FATAL_ERROR "implausible trim: Q_A = ${torque} N m, u = ${u} V\n${text}")
endif()
message(STATUS "the installed colibri trimmed the stand with the out-of-tree plugin: "
               "${rpm} rpm at u = ${u} V, Q_A = ${torque} N m, i = ${current} A")
