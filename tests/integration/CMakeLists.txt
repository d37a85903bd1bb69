# The graspkit command as a user runs it: exit codes and messages (tests/support/expect.sh checks
# both), and the out-of-tree plugin built against the installed package.
set(expect "${PROJECT_SOURCE_DIR}/tests/support/expect.sh")
set(cfg "${PROJECT_SOURCE_DIR}/tests/fixtures/configs")
function(graspkit_cli_test name code regex)
  add_test(NAME cli.${name} COMMAND "${expect}" ${code} "${regex}" -- $<TARGET_FILE:graspkit_app> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")
endfunction()

graspkit_cli_test(version 0 "^graspkit ${PROJECT_VERSION}$" --version)
graspkit_cli_test(help 0 "plan +Plan one grasp" --help)
graspkit_cli_test(plan_help 0 "--set K=V" plan --help)
graspkit_cli_test(no_subcommand 1 "A subcommand is required")
graspkit_cli_test(plan_without_config 1 "CONFIG is required" plan)
graspkit_cli_test(plugins_list 0 "fixed +graspkit.ContactSelector +2.1 +Contacts given in the config" plugins list)
graspkit_cli_test(plugins_list_json 0 "\"interface\": \"graspkit.ContactSelector\"" plugins list --json)
graspkit_cli_test(plugins_show 0 "points +matrix +\\(required\\) +m" plugins show fixed)
# An IndexEvaluator's declared outputs (IndexEvaluator 1.2), with the primary's direction.
graspkit_cli_test(plugins_show_outputs 0 "epsilon_l1 +scalar +1 +primary, larger +L1 epsilon"
                  plugins show ferrari_canny)
graspkit_cli_test(plugins_show_unknown 2 "no plugin named 'fixd' \\(did you mean 'fixed'\\?\\)" plugins show fixd)
graspkit_cli_test(plan_missing_file 1 "config error: /nonexistent.yaml: cannot open config file" plan /nonexistent.yaml)
graspkit_cli_test(plan_unknown_plugin 2 "unknown_key.yaml:7:13: stages.forces.plugin: no plugin named 'uniform_forces_missing'" plan ${cfg}/unknown_key.yaml)
graspkit_cli_test(plan_duplicate_key 1 "duplicate_key.yaml:3:3: grasp.friction: duplicate key" plan ${cfg}/duplicate_key.yaml)
graspkit_cli_test(plan_bad_value 1 "bad_value.yaml:2:11: fingertip.radius: expected a number, got 'twelve'" plan ${cfg}/bad_value.yaml)
graspkit_cli_test(plan_bad_set 1 "--set grasp: expected KEY=VALUE" plan ${cfg}/bad_value.yaml --set grasp)

add_test(NAME install.out_of_tree_plugin
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh" "${PROJECT_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_BUILD_TYPE}" "${CMAKE_CXX_FLAGS}")
set_tests_properties(install.out_of_tree_plugin PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH="
                     TIMEOUT 600 RUN_SERIAL ON)

foreach(mode eq15 eq16)
  add_test(NAME reference.paper_${mode}
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/paper_reference.sh" $<TARGET_FILE:graspkit_app>
                   "${PROJECT_SOURCE_DIR}" ${mode})
  set_tests_properties(reference.paper_${mode} PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH="
                       PASS_REGULAR_EXPRESSION "all 10 keys match the reference")
endforeach()
graspkit_cli_test(plan_default 0 "method +max_psi" plan ${PROJECT_SOURCE_DIR}/configs/default.yaml)

# The servo command (issue 8); the driver itself is tested in tests/unit/herkulex.
graspkit_cli_test(servo_move_dry_run 0 "tx FF FF 0C FE 06 82 7C 2D 58 02 04 04"
                  servo move --dry-run --port none --id 4 --count 600 --playtime 0.5)
graspkit_cli_test(servo_move_out_of_range 3 "goal count 1010 is outside DRS-0201's default limits 21..1002"
                  servo move --dry-run --port none --id 4 --count 1010)
graspkit_cli_test(servo_scan_no_port 3 "serial port /nonexistent/tty: cannot open: No such file"
                  servo scan --port /nonexistent/tty)
graspkit_cli_test(servo_emulate_bad_fault 3 "unknown kind 'melt'" servo emulate --faults 3:melt)
graspkit_cli_test(plugins_show_herkulex 0 "limit_policy +string +refuse" plugins show herkulex)
add_test(NAME cli.servo_emulate_scan_move
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/servo_emulate.sh" $<TARGET_FILE:graspkit_app>)
set_tests_properties(cli.servo_emulate_scan_move PROPERTIES TIMEOUT 30)

# Issue 6: contacts chosen by force_closure, on the pentagon and on a mesh object; the table shows
# the ranked candidates and the drop counts, the JSON the selection object.
graspkit_cli_test(plan_pentagon_auto 0 "selection +10 candidates kept of 7770 considered; score = psi \\(pinv_polygon \\+ contact_margin\\)"
                  plan ${PROJECT_SOURCE_DIR}/configs/pentagon_auto.yaml)
graspkit_cli_test(plan_pentagon_auto_json 0 "\"dropped\": \\{"
                  plan ${PROJECT_SOURCE_DIR}/configs/pentagon_auto.yaml --json)
graspkit_cli_test(plan_rounded_box_auto 0 "feasible +yes"
                  plan ${PROJECT_SOURCE_DIR}/configs/rounded_box_auto.yaml)
# Issue 19, reaching: contacts on the box's surface, the palm searched from any side.
graspkit_cli_test(plan_spatial_auto 0 "clearance +object [0-9.]+ mm \\([a-z0-9_]+\\), support [0-9.]+ mm, joint margin"
                  plan ${PROJECT_SOURCE_DIR}/configs/spatial_auto.yaml)

# graspkit run: plan + IK + the simulator (issue 7). Files go to the build tree.
set(run_out "${CMAKE_CURRENT_BINARY_DIR}/run")
set(paper "${PROJECT_SOURCE_DIR}/configs/paper_pentagon.yaml")
graspkit_cli_test(run_help 0 "--output DIR" run --help)
graspkit_cli_test(run_paper 0 "converged +yes" run ${paper} --output ${run_out}/paper)
graspkit_cli_test(run_paper_fig6_error 0 "\"converged\": true" run ${paper} --json
  --output ${run_out}/fig6b --set "stages.actuator.with.initial_offset=[0.001,0.001,0]"
  --set "stages.actuator.with.initial_rotation=[0,0,-0.1]" --set stages.actuator.with.hold_time=0.3)
graspkit_cli_test(run_paper_lift 0 "\"held\": true" run ${paper} --json --output ${run_out}/lift
  --set stages.actuator.with.lift_height=0.02 --set stages.actuator.with.lift_speed=0.1
  --set stages.actuator.with.hold_time=0.3 --set stages.actuator.with.lift_hold=0.2)
graspkit_cli_test(run_paper_lost 0 "object lost" run ${paper} --output ${run_out}/lost
  --set stages.forces.with.maximize_psi=false --set "stages.actuator.with.initial_offset=[-0.012,0,0]"
  --set stages.actuator.with.hold_time=0.3)
graspkit_cli_test(run_unreachable_not_executed 0 "not executed: the plan is infeasible \\(ik:" run ${paper}
  --output ${run_out}/unreachable --set "hand.palm_xyz=[0,0,0.5]")
if(GRASPKIT_HAVE_MUJOCO)
  # The same lift in MuJoCo (issue 15): the plugin name is the only change.
  graspkit_cli_test(run_paper_mujoco_lift 0 "\"held\": true" run ${paper} --json
    --output ${run_out}/mujoco_lift --set stages.actuator.plugin=mujoco
    --set stages.actuator.with.lift_height=0.02 --set stages.actuator.with.lift_speed=0.1
    --set stages.actuator.with.hold_time=0.3 --set stages.actuator.with.lift_hold=0.2)
  graspkit_cli_test(plugins_list_mujoco 0 "mujoco +graspkit.Actuator" plugins list)
endif()
graspkit_cli_test(run_default_actuator_is_sim 0 "execution +done \\(sim\\)" run ${paper}
  --output ${run_out}/default --set stages.actuator=null --set stages.actuator.with.hold_time=0.2)
graspkit_cli_test(plan_validates_actuator 1 "stages.actuator.with.lift_heigth: unknown key \\(did you mean 'lift_height'\\?\\)"
  plan ${paper} --set stages.actuator.with.lift_heigth=0.05)
add_test(NAME cli.run_same_config_same_csv
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_determinism.sh" $<TARGET_FILE:graspkit_app> ${paper}
                 "${run_out}/determinism")
set_tests_properties(cli.run_same_config_same_csv PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")
add_test(NAME cli.run_sigint_stops_cleanly
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_sigint.sh" $<TARGET_FILE:graspkit_app> ${paper}
                 "${run_out}/sigint")
set_tests_properties(cli.run_sigint_stops_cleanly PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")

# graspkit run with the herkulex actuator on the emulator (issues 7 + 8 together).
add_test(NAME cli.run_herkulex_on_emulator
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_herkulex.sh" $<TARGET_FILE:graspkit_app> ${paper}
                 "${run_out}/herkulex")
set_tests_properties(cli.run_herkulex_on_emulator PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH="
                     TIMEOUT 60 PASS_REGULAR_EXPRESSION "all 9 joints reached their targets; torque off")

# Contacts chosen by force_closure with the palm pose searched per candidate (hand.palm_pose: auto).
graspkit_cli_test(plan_pentagon_auto_palm_auto 0 "\"feasible\": true"
                  plan ${PROJECT_SOURCE_DIR}/configs/pentagon_auto.yaml --json --set hand.palm_pose=auto
                  --set hand.palm_xyz=null --set hand.palm_rpy=null)

# graspkit compare (issue 9): the whole command on a tiny comparison, and its plots.
add_test(NAME cli.compare_tiny
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/compare_cli.sh" $<TARGET_FILE:graspkit_app>
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/compare")
set_tests_properties(cli.compare_tiny PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "Ctrl-C and plots ok")
graspkit_cli_test(compare_bad_variant_flag 1 "--variant eq15: expected NAME:KEY=VALUE"
                  compare ${paper} --variant eq15 --output ${CMAKE_CURRENT_BINARY_DIR}/compare/bad)
graspkit_cli_test(compare_variant_unknown_plugin 2 "variant 'x' on problem 'paper_pentagon': .*no plugin named 'pinv_polygn' \\(did you mean 'pinv_polygon'\\?\\)"
                  compare ${paper} --variant x:stages.forces.plugin=pinv_polygn --output ${CMAKE_CURRENT_BINARY_DIR}/compare/bad)
# An unknown simulator fails before any cell runs (issue 15: simulate.plugin is sim or mujoco).
graspkit_cli_test(compare_unknown_simulator 2 "no plugin named 'mujco'.*did you mean 'mujoco'|no plugin named 'mujco'"
                  compare ${PROJECT_SOURCE_DIR}/configs/compare_paper_sim.yaml --set simulate.plugin=mujco
                  --set "problems=[base]" --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/compare/bad_sim)
# Issue 17: a variant switching a stage's plugin drops the old plugin's with: and says so.
graspkit_cli_test(compare_switched_plugin_drops_with 0 "variant 'x': stages.forces.plugin is exact_max_psi, not the problem's pinv_polygon, so pinv_polygon's stages.forces.with \\{maximize_psi\\} is dropped"
                  compare ${paper} --quiet --set "stages.forces.with={maximize_psi: false}"
                  --variant x:stages.forces.plugin=exact_max_psi --output ${CMAKE_CURRENT_BINARY_DIR}/compare/switched)
graspkit_cli_test(compare_without_variants 1 "no variants: add variants: or --variant NAME:KEY=VALUE"
                  compare ${paper} --output ${CMAKE_CURRENT_BINARY_DIR}/compare/bad)
# Issue 19: problems given as meshes with masses (configs/compare_ycb.yaml's problems replaced by two
# on the shipped rounded box, so no YCB file is needed; 40 samples keep it to ~1 s of CPU): one
# with the hand (reachable 1/1), one without (no reachable count: nothing to reach).
set(ycb_cheap "{stages.contacts.with: {samples: 40, seed: 1, max_scored: 20, top_k: 1}}")
graspkit_cli_test(compare_mesh_problems 0 "reachable \\(palm found\\) +1/1 +1/1$"
                  compare ${PROJECT_SOURCE_DIR}/configs/compare_ycb.yaml --quiet
                  --set "variants=[{name: max_psi, set: {}}, {name: min_force, set: {stages.forces.plugin: min_force}}]"
                  --set "problems=[{name: box, mesh: objects/rounded_box.stl, mass: 0.05, set: ${ycb_cheap}}, {name: turned, mesh: objects/rounded_box.stl, mass: 0.2, rpy: [0, 0, 1.5708], set: {stages.contacts.with: {samples: 40, seed: 1, max_scored: 20, top_k: 1}, hand: null, stages.ik: null, stages.actuator: null}}]"
                  --output ${CMAKE_CURRENT_BINARY_DIR}/compare_mesh_problems)
set_tests_properties(cli.compare_mesh_problems PROPERTIES FIXTURES_SETUP compare_mesh_results)
# scripts/plot success on that folder (not under compare/, which cli.compare_tiny clears when it
# starts): one "wrote" line with the counts per outcome and variant.
add_test(NAME scripts.plot_success
         COMMAND "${expect}" 0 "wrote .*success_per_problem.png: planned max_psi 2/2; .*reachable \\(palm found\\) max_psi 1/1;"
                 -- "${PROJECT_SOURCE_DIR}/scripts/plot" success ${CMAKE_CURRENT_BINARY_DIR}/compare_mesh_problems)
set_tests_properties(scripts.plot_success PROPERTIES FIXTURES_REQUIRED compare_mesh_results)
graspkit_cli_test(compare_mesh_problem_without_mass 1 "--set problems=.*: problems\\[0\\]\\.mass: missing: the object's mass in kg"
                  compare ${PROJECT_SOURCE_DIR}/configs/compare_ycb.yaml --quiet
                  --set "problems=[{name: box, mesh: objects/rounded_box.stl}]"
                  --output ${CMAKE_CURRENT_BINARY_DIR}/compare/bad)
# scripts/plot compare on a synthetic results folder (tests/reference/make_fake_compare_results.py).
add_test(NAME scripts.plot_compare
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/plot_compare.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(scripts.plot_compare PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION "6 PNGs, optional plots skipped")
# A folder with other files in it is refused before any work (made by the test itself).
set(not_results "${CMAKE_CURRENT_BINARY_DIR}/compare_not_results")
add_test(NAME cli.compare_output_not_results
         COMMAND sh -c "mkdir -p '${not_results}' && touch '${not_results}/notes.txt' && exec \"$0\" \"$@\""
                 "${expect}" 3 "--output .*compare_not_results: exists and is not a graspkit compare results folder"
                 -- $<TARGET_FILE:graspkit_app> compare ${cfg}/compare_tiny.yaml --output ${not_results})
set_tests_properties(cli.compare_output_not_results PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")

# graspkit view (issue 16): the pages of a plan, a run and a comparison (view_cli.sh writes them
# and checks determinism and bad input), then the same pages in headless Chromium
# (tests/browser/view_pages.py: no JavaScript error, the scene objects, a drawn canvas).
set(view_out "${CMAKE_CURRENT_BINARY_DIR}/view")
graspkit_cli_test(view_help 0 "RESULT TEXT REQUIRED +a plan or run JSON" view --help)
graspkit_cli_test(view_without_result 1 "RESULT is required" view)
add_test(NAME cli.view_pages
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/view_cli.sh" $<TARGET_FILE:graspkit_app>
                 "${PROJECT_SOURCE_DIR}" "${view_out}")
set_tests_properties(cli.view_pages PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=" TIMEOUT 120
                     FIXTURES_SETUP view_pages
                     PASS_REGULAR_EXPRESSION "deterministic; bad input refused")
# The browser checks the page's JavaScript, which sanitizers do not change: once, in the
# uninstrumented presets (about 20 s), while cli.view_pages runs the C++ under ASan too.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME browser.view_pages
           COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/tests/browser/view_pages.py" "${view_out}")
  set_tests_properties(browser.view_pages PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED view_pages
                       PASS_REGULAR_EXPRESSION "pages ok in Chromium")
endif()
# Issue 14: hostile input, signals and output safety.
set(hostile "${CMAKE_CURRENT_BINARY_DIR}/hostile")
file(MAKE_DIRECTORY "${hostile}")
file(WRITE "${hostile}/self_alias.yaml" "loop: &a [*a]\n")
graspkit_cli_test(plan_self_alias 1 "self_alias.yaml:1:11: invalid YAML: this alias refers to a node that contains it"
                  plan ${hostile}/self_alias.yaml)
graspkit_cli_test(plan_dev_zero 1 "/dev/zero: is not a regular file" plan /dev/zero)
graspkit_cli_test(plan_empty_set_value 1 "--set grasp.friction=: no value after '='"
                  plan ${paper} --set grasp.friction=)
graspkit_cli_test(plan_infinite_height 1 "object.prism.height: expected a finite number, got '.inf'"
                  plan ${paper} --set object.prism.height=.inf)
# Was an unbounded allocation (1e6 m polygon) in the candidate sampling.
graspkit_cli_test(plan_huge_polygon_budget 0 "more than max_candidates = 400 \\(is the polygon in metres"
                  plan ${PROJECT_SOURCE_DIR}/configs/pentagon_auto.yaml --json
                  --set "object.prism.polygon=[[1e6,0],[0,1e6],[-1e6,0],[0,-1e6]]")
graspkit_cli_test(servo_move_playtime_floor 1 "--playtime: 0 is outside 0.1 .. 2.856"
                  servo move --dry-run --port none --id 4 --count 600 --playtime 0)
graspkit_cli_test(servo_move_nan_deg 1 "--deg: 'nan' is not a finite number"
                  servo move --dry-run --port none --id 4 --deg nan)
graspkit_cli_test(servo_move_huge_deg 1 "--deg: 1e300 is outside -360 .. 360"
                  servo move --dry-run --port none --id 4 --deg 1e300)
graspkit_cli_test(servo_scan_reversed_range 1 "--from 9 is after --to 1"
                  servo scan --dry-run --port none --from 9 --to 1)
add_test(NAME cli.output_safety
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/output_safety.sh" $<TARGET_FILE:graspkit_app>
                 "${PROJECT_SOURCE_DIR}" "${hostile}/output")
set_tests_properties(cli.output_safety PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=" TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "foreign files kept, own folders replaced")
add_test(NAME cli.run_herkulex_signals
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_herkulex_signals.sh" $<TARGET_FILE:graspkit_app>
                 ${paper} "${hostile}/signals")
set_tests_properties(cli.run_herkulex_signals PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH="
                     TIMEOUT 90 PASS_REGULAR_EXPRESSION "every signal stopped the run cleanly")
add_test(NAME cli.servo_read_failures
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/servo_read_failures.sh" $<TARGET_FILE:graspkit_app>)
set_tests_properties(cli.servo_read_failures PROPERTIES TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "failed reads are errors")

# Issue 19: contacts chosen on a mesh's surface for a spatial problem (surface_sampler), ranked
# by min_force + ferrari_canny; 150 samples, every triple considered.
add_test(NAME cli.plan_spatial_surface
         COMMAND "${expect}" 0
                 "selection +5 candidates kept of 551300 considered; score = epsilon_l1 \\(min_force \\+ ferrari_canny\\)"
                 --absent "feasible +no" -- $<TARGET_FILE:graspkit_app> plan
                 ${PROJECT_SOURCE_DIR}/configs/spatial_surface.yaml)
set_tests_properties(cli.plan_spatial_surface PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")

# Issue 17: the host checks what plugins return. Plugins that break one contract rule each
# (tests/fixtures/plugins/contract_breakers.cpp) give a failed plan, exit 0 like any plan that is
# not feasible, with a reason naming the plugin, its library and the rule with its numbers.
function(graspkit_contract_test name regex)
  add_test(NAME cli.contract_${name}
           COMMAND "${expect}" 0 "${regex}" --absent "feasible +yes" --
                   $<TARGET_FILE:graspkit_app> ${ARGN})
  set_tests_properties(cli.contract_${name} PROPERTIES
                       ENVIRONMENT "GRASPKIT_PLUGIN_PATH=${GRASPKIT_FIXTURE_CONTRACT_DIR}")
endfunction()
set(contract_forces plan ${paper} --set stages.forces.plugin=contract_forces)
graspkit_contract_test(forces_negative
  "reason +forces plugin 'contract_forces' \\(graspkit_fixture_contract.so\\): contact 2 normal force -0.5 N is negative"
  ${contract_forces} --set stages.forces.with.breaks=negative)
graspkit_contract_test(forces_unbalanced_json
  "\"reason\": \"forces plugin 'contract_forces' \\(graspkit_fixture_contract.so\\): the forces are not in equilibrium: net force"
  ${contract_forces} --set stages.forces.with.breaks=unbalanced --json)
graspkit_contract_test(forces_nan "contact 1 normal force nan N is not finite"
  ${contract_forces} --set stages.forces.with.breaks=nan)
graspkit_contract_test(forces_short "normal_n has 2 entries for 3 contacts"
  ${contract_forces} --set stages.forces.with.breaks=short)
graspkit_contract_test(forces_cone "contact 1 is outside its friction cone"
  ${contract_forces} --set stages.forces.with.breaks=outside_cone)
graspkit_contract_test(contacts_off_object
  "contacts plugin 'contract_contacts' \\(graspkit_fixture_contract.so\\): candidate 1: contact 2 at .* is 5.00 mm off the object's surface"
  plan ${paper} --set "stages.contacts={plugin: contract_contacts, with: {breaks: off_object}}")
graspkit_contract_test(index_nan "index plugin 'contract_index' \\(graspkit_fixture_contract.so\\): primary scalar score = nan is not finite"
  plan ${paper} --set "stages.index={plugin: contract_index, with: {breaks: nan}}")
graspkit_contract_test(ik_fk "ik plugin 'contract_ik' \\(graspkit_fixture_contract.so\\): finger 1: forward kinematics of the returned angles puts the fingertip"
  plan ${paper} --set stages.ik.plugin=contract_ik)
graspkit_contract_test(run_actuator_nan "actuator plugin 'contract_actuator' \\(graspkit_fixture_contract.so\\): report field 'final_position_error_m' = nan is not finite"
  run ${paper} --output ${run_out}/contract_actuator --set stages.actuator.plugin=contract_actuator)
