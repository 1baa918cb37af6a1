cmake_minimum_required(VERSION 3.10)
project(wallfollow_rl)
# catkin_lint -W2 (test_catkin_lint) reports nothing else: the target names spell the package's
# name, and lists are grouped by meaning rather than sorted.
#catkin_lint: ignore literal_project_name unsorted_list

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp
  std_msgs
  sensor_msgs
  geometry_msgs
  nav_msgs
  std_srvs
  tf2_ros
  visualization_msgs
  pluginlib
  rosbag
  topic_tools
  tf2_msgs
  nodelet
  rosgraph_msgs
  message_generation
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)
find_package(yaml-cpp REQUIRED)

# The Python package python/wallfollow_rl (setup.py), beside the generated messages; before
# generate_messages, as catkin requires.
catkin_python_setup()

add_message_files(FILES
  Collision.msg
  EpisodeStats.msg
  RecordCounts.msg
  RecordStatus.msg
  Transition.msg
)
add_service_files(FILES
  Reset.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wallfollow_rl_core
  CATKIN_DEPENDS roscpp std_msgs sensor_msgs geometry_msgs nav_msgs std_srvs tf2_ros
                 visualization_msgs pluginlib rosbag topic_tools tf2_msgs nodelet rosgraph_msgs
                 message_runtime
)

include_directories(include ${catkin_INCLUDE_DIRS} ${ODE_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

# =====================================================================================
# Core sources: the ROS-free library (no ros/ header may be included from these files).
# =====================================================================================

# ---- simulator core (world, ray casting, robot, LDS-01 model) ----
set(SIM_CORE_SOURCES
  src/core/sim/world.cpp
  src/core/sim/world_yaml.cpp
  src/core/sim/ray_caster.cpp
  src/core/sim/ray_caster_grid.cpp
  src/core/sim/ray_caster_view.cpp
  src/core/sim/uniform_grid.cpp
  src/core/sim/lds_model.cpp
  src/core/sim/sim_world.cpp
  src/core/sim/sim_randomisation.cpp
)

# ---- end simulator core ----



# ---- learner core (discretiser, reward, exploration, Q-table, episodes) ----
set(LEARN_CORE_SOURCES
  src/core/learning/scan_sectors.cpp
  src/core/learning/actions.cpp
  src/core/learning/greedy_policy.cpp
  src/core/learning/state_space.cpp
  src/core/learning/reward.cpp
  src/core/learning/exploration.cpp
  src/core/learning/q_table_file.cpp
  src/core/learning/table_config.cpp
  src/core/learning/table_format_one.cpp
  src/core/io/text_file.cpp
  src/core/io/yaml_reader.cpp
  src/core/io/atomic_write.cpp
  src/core/io/output_lock.cpp
  src/core/learning/update_strategy.cpp
  src/core/learning/strategy_loader.cpp
  src/core/learning/experiment_setup.cpp
  src/core/learning/episode_tracker.cpp
  src/core/learning/watched_states.cpp
  src/core/learning/agent.cpp
  src/core/learning/agent_config.cpp
  src/core/learning/hand_table.cpp
  src/core/learning/episode_log.cpp
  src/core/learning/training_eta.cpp
  src/core/learning/start_selector.cpp
)

# ---- end learner core ----

# ---- evaluation core (metrics accumulator, PD baseline) ----
set(EVAL_CORE_SOURCES
  src/core/evaluation/evaluation.cpp
  src/core/evaluation/pd_wall_follower.cpp
  src/core/evaluation/evaluation_report.cpp
  src/core/evaluation/command_alignment.cpp
  src/core/evaluation/sample_pairing.cpp
  src/core/evaluation/world_evaluation.cpp
)
# ---- end evaluation core ----



add_library(wallfollow_rl_core ${SIM_CORE_SOURCES} ${LEARN_CORE_SOURCES} ${EVAL_CORE_SOURCES})
target_link_libraries(wallfollow_rl_core ${ODE_LIBRARIES} ${YAML_CPP_LIBRARIES})



# =====================================================================================
# Simulator: ROS adapter and node
# =====================================================================================
# ---- simulator targets ----
add_library(wallfollow_rl_simulator_ros src/ros/simulator/simulator_ros.cpp src/ros/simulator/simulator_params.cpp
            src/ros/simulator/simulator_publisher.cpp)
add_dependencies(wallfollow_rl_simulator_ros ${PROJECT_NAME}_generate_messages_cpp)
# wallfollow_rl_in_process: resolveConditions, a training's conditions as the learner resolves them.
target_link_libraries(wallfollow_rl_simulator_ros wallfollow_rl_core wallfollow_rl_in_process ${catkin_LIBRARIES})

add_executable(simulator src/nodes/simulator_node.cpp)
target_link_libraries(simulator wallfollow_rl_simulator_ros)

# Benchmarks (bench/): timings are printed, never asserted.
add_executable(bench_lockstep_controller bench/lockstep_controller.cpp)
add_dependencies(bench_lockstep_controller ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(bench_lockstep_controller ${catkin_LIBRARIES})
add_executable(bench_transport_probe bench/transport_probe.cpp)
target_link_libraries(bench_transport_probe ${catkin_LIBRARIES})
add_executable(bench_scan bench/bench_scan.cpp)
target_link_libraries(bench_scan wallfollow_rl_core)
add_executable(bench_world bench/bench_world.cpp)
target_link_libraries(bench_world wallfollow_rl_core)
target_compile_definitions(bench_world PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_compile_definitions(bench_scan PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

# ---- end simulator targets ----



# =====================================================================================
# Learner: update-strategy plugins, ROS adapter and node
# =====================================================================================
# ---- learner targets ----
# The strategies' names are listed once, in strategies_plugins.xml: pluginlib reads it, and the
# built-in strategies (the fallback without ROS) are generated from it.
file(READ strategies_plugins.xml STRATEGIES_XML)
string(REGEX MATCHALL "<class [^>]*>" STRATEGY_CLASSES "${STRATEGIES_XML}")
set(BUILTIN_STRATEGY_ENTRIES "")
foreach(c ${STRATEGY_CLASSES})
  if(NOT c MATCHES "[ \t\r\n]name=\"([A-Za-z0-9_]+)\"")
    message(FATAL_ERROR "strategies_plugins.xml: a <class> without a name: ${c}")
  endif()
  set(strategy_name "${CMAKE_MATCH_1}")
  if(NOT c MATCHES "[ \t\r\n]type=\"([A-Za-z0-9_:]+)\"")
    message(FATAL_ERROR "strategies_plugins.xml: class ${strategy_name} has no type")
  endif()
  string(APPEND BUILTIN_STRATEGY_ENTRIES "  { \"${strategy_name}\", &make<${CMAKE_MATCH_1}> },\n")
endforeach()
set(BUILTIN_STRATEGY_TABLE ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_strategy_table.inc)
configure_file(src/strategies/builtin_strategy_table.inc.in ${BUILTIN_STRATEGY_TABLE})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS strategies_plugins.xml)

# The plugin library's name is fixed by strategies_plugins.xml.
add_library(wallfollow_rl_strategies
  src/strategies/q_learning.cpp
  src/strategies/sarsa.cpp
  src/strategies/sarsa_lambda.cpp
  src/strategies/expected_sarsa.cpp
  src/strategies/double_q.cpp
  src/strategies/builtin_strategies.cpp
)
target_compile_definitions(wallfollow_rl_strategies PRIVATE BUILTIN_STRATEGY_TABLE="${BUILTIN_STRATEGY_TABLE}")
target_link_libraries(wallfollow_rl_strategies wallfollow_rl_core ${catkin_LIBRARIES})

# The loader every program picks strategies by name with: pluginlib, the built-ins as fallback.
add_library(wallfollow_rl_strategy_loader src/strategies/plugin_strategy_loader.cpp)
target_link_libraries(wallfollow_rl_strategy_loader wallfollow_rl_strategies ${catkin_LIBRARIES})

add_executable(make_hand_table src/tools/make_hand_table.cpp)
target_link_libraries(make_hand_table wallfollow_rl_core)

add_library(wallfollow_rl_learner_ros
  src/ros/learner/learner_ros.cpp
  src/ros/learner/learner_params.cpp
  src/ros/learner/learner_setup.cpp
  src/ros/learner/learner_output.cpp
  src/ros/learner/learner_progress.cpp
  src/ros/learner/collision_tracker.cpp
  src/ros/learner/episode_loop.cpp
  src/ros/learner/reset_client.cpp
  src/ros/learner/run_controller.cpp
)
target_compile_definitions(wallfollow_rl_learner_ros PRIVATE WALLFOLLOW_RL_VERSION="${wallfollow_rl_VERSION}")
target_link_libraries(wallfollow_rl_learner_ros wallfollow_rl_core wallfollow_rl_in_process wallfollow_rl_strategy_loader
                      ${catkin_LIBRARIES})
add_dependencies(wallfollow_rl_learner_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(learner src/nodes/learner_node.cpp)
target_link_libraries(learner wallfollow_rl_learner_ros)


# ---- end learner targets ----



# =====================================================================================
# Evaluation, baselines and tools
# =====================================================================================
# ---- evaluation targets ----
add_executable(evaluator src/nodes/evaluator_node.cpp src/ros/evaluator/evaluator_ros.cpp src/ros/evaluator/evaluator_streams.cpp
               src/ros/evaluator/evaluator_simulator.cpp src/ros/evaluator/evaluator_result.cpp)
target_link_libraries(evaluator wallfollow_rl_core ${catkin_LIBRARIES})
add_dependencies(evaluator ${PROJECT_NAME}_generate_messages_cpp)

add_executable(pd_follower src/nodes/pd_follower_node.cpp src/ros/pd_follower/pd_follower_ros.cpp)
target_link_libraries(pd_follower wallfollow_rl_core ${catkin_LIBRARIES})

install(TARGETS evaluator pd_follower RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS
  scripts/evaluate_behaviours.py
  scripts/run_experiments.py
  scripts/plot_learning.py
  scripts/plot_trajectory.py
  scripts/plot_world_gallery.py
  scripts/watched_counterfactual.py
  scripts/launch_checked.py
  experiments/suite.py
  experiments/refine_table.py
  scripts/convert_world.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# suite.py imports it from beside itself.
install(FILES experiments/suite_pictures.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# Their suites and presets (suite.py finds them there when run from the install space).
install(DIRECTORY experiments/suites experiments/presets DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/experiments)

# ---- end evaluation targets ----



# =====================================================================================
# In-process trainer (lead)
# =====================================================================================
# ---- lead tools ----
add_library(wallfollow_rl_in_process src/training/in_process_trainer.cpp src/training/greedy_runs.cpp
            src/training/greedy_evaluation.cpp src/training/training_run.cpp
            src/training/checkpoint_selection.cpp)
target_link_libraries(wallfollow_rl_in_process wallfollow_rl_core)

add_executable(train_fast src/tools/train_fast.cpp)
target_compile_definitions(train_fast PRIVATE WALLFOLLOW_RL_VERSION="${wallfollow_rl_VERSION}"
                           WALLFOLLOW_RL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(train_fast wallfollow_rl_in_process wallfollow_rl_strategy_loader ${catkin_LIBRARIES})

# The PD baseline's nearest actions per discrete state (a learner-independent look at the watched
# states).
add_executable(pd_state_actions src/tools/pd_state_actions.cpp)
target_compile_definitions(pd_state_actions PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pd_state_actions wallfollow_rl_in_process wallfollow_rl_strategy_loader ${catkin_LIBRARIES})
# ---- end lead tools ----



# ---- rosbag tools ----
# Offline learning (core, ROS-free) and the bag comparison of evaluate mode join the existing
# libraries here, so the other sections stay untouched.
target_sources(wallfollow_rl_core PRIVATE src/core/offline/offline_learner.cpp src/core/offline/recorded_actions.cpp)
target_sources(wallfollow_rl_learner_ros PRIVATE src/ros/learner/bag_comparison.cpp)

add_library(wallfollow_rl_bag src/ros/bag/bag_steps.cpp)
add_dependencies(wallfollow_rl_bag ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(wallfollow_rl_bag wallfollow_rl_core ${catkin_LIBRARIES})

add_executable(learn_from_bag src/tools/learn_from_bag.cpp)
target_compile_definitions(learn_from_bag PRIVATE WALLFOLLOW_RL_VERSION="${wallfollow_rl_VERSION}")
target_link_libraries(learn_from_bag wallfollow_rl_bag wallfollow_rl_strategy_loader ${catkin_LIBRARIES})
install(TARGETS learn_from_bag RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Lossless recording: the verdict (core), the producers' ledger (simulator and learner) and the
# recorder node that replaces `rosbag record` in record.launch.
target_sources(wallfollow_rl_core PRIVATE src/core/io/record_check.cpp)
add_library(wallfollow_rl_record_ledger src/ros/bag/record_ledger.cpp)
add_dependencies(wallfollow_rl_record_ledger ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(wallfollow_rl_record_ledger ${catkin_LIBRARIES})
target_link_libraries(wallfollow_rl_simulator_ros wallfollow_rl_record_ledger)
target_link_libraries(wallfollow_rl_learner_ros wallfollow_rl_record_ledger)
add_executable(bag_recorder src/nodes/bag_recorder_node.cpp src/ros/bag/bag_recorder.cpp src/ros/bag/split_bag.cpp)
add_dependencies(bag_recorder ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(bag_recorder wallfollow_rl_core ${catkin_LIBRARIES})
install(TARGETS bag_recorder RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS wallfollow_rl_record_ledger
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
# ---- end rosbag tools ----



# ---- world generator ----
# Seeded generated worlds (core, ROS-free) and the tool that writes them as YAML; the core sources
# join the existing library here, so the other sections stay untouched.
target_sources(wallfollow_rl_core PRIVATE src/core/sim/world_yaml_writer.cpp src/core/sim/world_generator.cpp
               src/core/sim/world_generator_checks.cpp src/core/sim/world_list.cpp src/core/sim/world_tiling.cpp)
target_sources(wallfollow_rl_core PRIVATE src/core/sim/world_families.cpp src/core/sim/world_families_rooms.cpp
               src/core/sim/world_families_objects.cpp)
add_executable(generate_world src/tools/generate_world.cpp)
target_link_libraries(generate_world wallfollow_rl_core ${catkin_LIBRARIES})
add_executable(tile_worlds src/tools/tile_worlds.cpp)
target_link_libraries(tile_worlds wallfollow_rl_core ${catkin_LIBRARIES})
# ---- end world generator ----



# ---- nodelets ----
# The simulator, the learner and the PD follower as nodelets (nodelet_plugins.xml fixes the
# library's name), for lockstep within one process (train.launch nodelet:=true).
add_library(wallfollow_rl_nodelets src/nodelets/loop_group.cpp src/nodelets/loop_nodelet.cpp src/nodelets/nodelets.cpp
            src/ros/pd_follower/pd_follower_ros.cpp)
add_dependencies(wallfollow_rl_nodelets ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(wallfollow_rl_nodelets wallfollow_rl_simulator_ros wallfollow_rl_learner_ros ${catkin_LIBRARIES})
install(TARGETS wallfollow_rl_nodelets
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# ---- end nodelets ----



# ---- turtlebot3 models ----
# model:=burger|waffle_pi (core, ROS-free): the body, scanner mount and speed limits per model.
target_sources(wallfollow_rl_core PRIVATE src/core/robot/turtlebot3_models.cpp)
# ---- end turtlebot3 models ----



# =====================================================================================
# Install
# =====================================================================================
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch worlds config urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The benchmark table (bench/README.md) and the launch files it runs; the other bench/ and scripts/
# tools work on a source checkout (`bash scripts/setup.sh`, `python3 bench/scaleout_bench.py`).
catkin_install_python(PROGRAMS bench/lockstep_table.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES bench/lockstep_bench.launch bench/transport_probe.launch
        DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/bench)
install(FILES strategies_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The nodes and tools, and the shared libraries they (and the strategy plugins) load.
install(TARGETS simulator learner make_hand_table train_fast pd_state_actions bench_scan bench_world bench_lockstep_controller bench_transport_probe
                generate_world tile_worlds
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS wallfollow_rl_core wallfollow_rl_simulator_ros wallfollow_rl_strategies wallfollow_rl_strategy_loader
                wallfollow_rl_learner_ros
                wallfollow_rl_in_process wallfollow_rl_bag
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})



# =====================================================================================
# Tests
# =====================================================================================
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Fixtures and helpers shared by the unit (test/unit) and integration (test/integration) tests.
  include_directories(test/support)

  # ---- simulator tests ----
  foreach(t test_world test_ray_caster test_ray_caster_view test_uniform_grid test_lds_model test_sim_world test_shipped_worlds test_world_generator
          test_world_tiling)
    catkin_add_gtest(${t} test/unit/${t}.cpp)
    target_link_libraries(${t} wallfollow_rl_core gtest_main)
    target_compile_definitions(${t} PRIVATE TEST_WORLDS_DIR="${PROJECT_SOURCE_DIR}/test/fixtures/worlds"
                                            WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  endforeach()
  target_link_libraries(test_shipped_worlds wallfollow_rl_in_process)  # scanLayoutOf
  target_link_libraries(test_world_generator wallfollow_rl_in_process)  # scanLayoutOf
  catkin_add_gtest(test_world_families test/unit/test_world_families.cpp)
  target_link_libraries(test_world_families wallfollow_rl_core wallfollow_rl_in_process gtest_main)
  catkin_add_gtest(test_sim_randomisation test/unit/test_sim_randomisation.cpp)
  target_link_libraries(test_sim_randomisation wallfollow_rl_core gtest_main)
  catkin_add_gtest(test_checkpoint_selection test/unit/test_checkpoint_selection.cpp)
  target_link_libraries(test_checkpoint_selection wallfollow_rl_in_process gtest_main)
  target_compile_definitions(test_checkpoint_selection PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  catkin_add_gtest(test_training_run test/unit/test_training_run.cpp)
  target_link_libraries(test_training_run wallfollow_rl_in_process wallfollow_rl_strategies gtest_main)
  target_compile_definitions(test_training_run PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

  add_executable(test_simulator_contract EXCLUDE_FROM_ALL test/integration/test_simulator_contract.cpp)
  add_dependencies(test_simulator_contract ${PROJECT_NAME}_generate_messages_cpp simulator)
  add_dependencies(tests test_simulator_contract)
  target_link_libraries(test_simulator_contract wallfollow_rl_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_simulator_contract PRIVATE SIMULATOR_EXE="$<TARGET_FILE:simulator>")
  add_rostest(test/integration/simulator_contract.test DEPENDENCIES test_simulator_contract)
  add_rostest(test/integration/simulator_realtime.test DEPENDENCIES test_simulator_contract)
  # bench_scan on a bad world or bad arguments: a named error and a non-zero exit, not an abort.
  catkin_add_gtest(test_bench_scan test/integration/test_bench_scan.cpp)
  target_link_libraries(test_bench_scan gtest_main)
  add_dependencies(test_bench_scan bench_scan)
  target_compile_definitions(test_bench_scan PRIVATE BENCH_SCAN_PATH="$<TARGET_FILE:bench_scan>"
                                                     TEST_WORLDS_DIR="${PROJECT_SOURCE_DIR}/test/fixtures/worlds")

  # The converted test worlds (worlds/test) and their converter, scripts/convert_world.py.
  catkin_add_gtest(test_test_worlds test/unit/test_test_worlds.cpp)
  target_link_libraries(test_test_worlds wallfollow_rl_core wallfollow_rl_in_process gtest_main)
  target_compile_definitions(test_test_worlds PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  catkin_add_gtest(test_convert_world test/integration/test_convert_world.cpp)
  target_link_libraries(test_convert_world wallfollow_rl_core wallfollow_rl_in_process gtest_main)
  target_compile_definitions(test_convert_world PRIVATE WALLFOLLOW_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
                                                        WALLFOLLOW_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/test/fixtures")

  # ---- end simulator tests ----



  # ---- learner tests ----
  catkin_add_gtest(test_scan_sectors test/unit/test_scan_sectors.cpp)
  target_link_libraries(test_scan_sectors wallfollow_rl_core gtest_main)

  # One gtest per core class; the ones reading config/ get the source directory.
  foreach(t state_space actions reward exploration q_table episode_tracker watched_states agent
            agent_config hand_table episode_log start_selector training_eta yaml_reader table_config
            parallel_for)
    catkin_add_gtest(test_${t} test/unit/test_${t}.cpp)
    target_link_libraries(test_${t} wallfollow_rl_core gtest_main)
    target_compile_definitions(test_${t} PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
  catkin_add_gtest(test_strategies test/unit/test_strategies.cpp)
  target_link_libraries(test_strategies wallfollow_rl_strategies gtest_main)
  target_link_libraries(test_agent wallfollow_rl_strategies)
  # The set-up the learner node, train_fast and learn_from_bag share, with the built-in strategies.
  catkin_add_gtest(test_experiment_setup test/unit/test_experiment_setup.cpp)
  target_link_libraries(test_experiment_setup wallfollow_rl_strategies gtest_main)
  target_compile_definitions(test_experiment_setup PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # pluginlib needs the package path: a rostest.
  add_rostest_gtest(test_plugin_loading test/integration/plugin_loading.test test/integration/test_plugin_loading.cpp)
  target_link_libraries(test_plugin_loading wallfollow_rl_strategy_loader ${catkin_LIBRARIES} gtest)

  # Trains a few episodes against the simulator through train.launch.
  add_rostest_gtest(test_train_end_to_end test/integration/train_end_to_end.test test/integration/test_train_end_to_end.cpp)
  target_link_libraries(test_train_end_to_end wallfollow_rl_core ${catkin_LIBRARIES} gtest)
  add_dependencies(test_train_end_to_end ${PROJECT_NAME}_generate_messages_cpp learner simulator)

  # ---- end learner tests ----



  # ---- evaluation tests ----
  catkin_add_gtest(test_evaluation test/unit/test_evaluation.cpp)
  target_link_libraries(test_evaluation wallfollow_rl_core gtest_main)
  catkin_add_gtest(test_pd_wall_follower test/unit/test_pd_wall_follower.cpp)
  target_link_libraries(test_pd_wall_follower wallfollow_rl_core gtest_main)
  catkin_add_gtest(test_evaluation_report test/unit/test_evaluation_report.cpp)
  target_link_libraries(test_evaluation_report wallfollow_rl_core gtest_main)
  catkin_add_gtest(test_command_alignment test/unit/test_command_alignment.cpp)
  target_link_libraries(test_command_alignment wallfollow_rl_core gtest_main)
  catkin_add_gtest(test_sample_pairing test/unit/test_sample_pairing.cpp)
  target_link_libraries(test_sample_pairing wallfollow_rl_core gtest_main)
  catkin_add_gtest(test_plot_scripts test/integration/test_plot_scripts.cpp)
  target_link_libraries(test_plot_scripts gtest_main)
  target_compile_definitions(test_plot_scripts PRIVATE
    WALLFOLLOW_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts"
    WALLFOLLOW_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures"
    WALLFOLLOW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/integration")
  catkin_add_gtest(test_train_fast test/integration/test_train_fast.cpp)
  target_link_libraries(test_train_fast gtest_main)
  add_dependencies(test_train_fast train_fast)
  add_dependencies(test_train_fast generate_world)
  target_compile_definitions(test_train_fast PRIVATE TRAIN_FAST_PATH="$<TARGET_FILE:train_fast>"
                             GENERATE_WORLD_PATH="$<TARGET_FILE:generate_world>")
  catkin_add_gtest(test_pd_state_actions test/integration/test_pd_state_actions.cpp)
  target_link_libraries(test_pd_state_actions gtest_main)
  add_dependencies(test_pd_state_actions pd_state_actions)
  target_compile_definitions(test_pd_state_actions PRIVATE PD_STATE_ACTIONS_PATH="$<TARGET_FILE:pd_state_actions>")
  add_rostest(test/integration/evaluator_pd.test)
  add_rostest(test/integration/evaluator_late_collision.test)
  # Malformed and empty scans into the training and run-mode learner and the PD follower.
  add_rostest(test/integration/learner_bad_scans.test DEPENDENCIES learner pd_follower)

  # scripts/lib.sh and package.xml cover every module, command and package used (dpkg -S).
  catkin_add_gtest(test_dependencies test/integration/test_dependencies.cpp)
  target_link_libraries(test_dependencies gtest_main)
  target_compile_definitions(test_dependencies PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # roslaunch --ros-args on every launch file: it loads, every argument documented.
  catkin_add_gtest(test_launch_args test/integration/test_launch_args.cpp)
  target_link_libraries(test_launch_args gtest_main)
  target_compile_definitions(test_launch_args PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # docs/nodes.md lists exactly the private parameters each node reads.
  catkin_add_gtest(test_node_params test/integration/test_node_params.cpp)
  target_link_libraries(test_node_params gtest_main)
  target_compile_definitions(test_node_params PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # catkin_lint -W2 on the package: no finding.
  catkin_add_gtest(test_catkin_lint test/integration/test_catkin_lint.cpp)
  target_link_libraries(test_catkin_lint gtest_main)
  target_compile_definitions(test_catkin_lint PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # launch_checked.py: the exit status and last line of setup.sh's training.
  # Faults injected into a lockstep training: simulator restarted, learner killed and resumed,
  # frozen clock, lost master.
  catkin_add_gtest(test_fault_injection test/integration/test_fault_injection.cpp)
  target_link_libraries(test_fault_injection gtest_main)
  add_dependencies(test_fault_injection learner simulator)
  target_include_directories(test_fault_injection PRIVATE test/support)
  target_compile_definitions(test_fault_injection PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # A run trains only what it was asked: finished runs resumed, one writer per folder, no inherited
  # parameter, misspelt sections, the Ctrl-C table.
  catkin_add_gtest(test_run_safety test/integration/test_run_safety.cpp)
  target_link_libraries(test_run_safety gtest_main)
  add_dependencies(test_run_safety learner simulator train_fast wallfollow_rl_nodelets)
  target_include_directories(test_run_safety PRIVATE test/support)
  target_compile_definitions(test_run_safety PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  catkin_add_gtest(test_launch_checked test/integration/test_launch_checked.cpp)
  target_link_libraries(test_launch_checked gtest_main)
  add_dependencies(test_launch_checked learner simulator)
  target_compile_definitions(test_launch_checked PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # train_fast --eval scores each start as evaluate.launch does.
  catkin_add_gtest(test_eval_equivalence test/integration/test_eval_equivalence.cpp)
  target_link_libraries(test_eval_equivalence gtest_main)
  add_dependencies(test_eval_equivalence learner simulator evaluator pd_follower train_fast)
  target_compile_definitions(test_eval_equivalence PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TRAIN_FAST_PATH="$<TARGET_FILE:train_fast>")

  # experiments/suite.py: variants (preset files) beside the PD on a suite's world sets and conditions.
  catkin_add_gtest(test_world_suite test/integration/test_world_suite.cpp)
  target_link_libraries(test_world_suite gtest_main)
  add_dependencies(test_world_suite train_fast generate_world)
  target_compile_definitions(test_world_suite PRIVATE WALLFOLLOW_EXPERIMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/experiments"
                             BIN_DIR="$<TARGET_FILE_DIR:train_fast>")

  # experiments/refine_table.py: a learned table's greedy actions refined by rollouts.
  catkin_add_gtest(test_refine_table test/integration/test_refine_table.cpp)
  target_link_libraries(test_refine_table gtest_main)
  add_dependencies(test_refine_table train_fast)
  target_compile_definitions(test_refine_table PRIVATE WALLFOLLOW_EXPERIMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/experiments"
                             WALLFOLLOW_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config" BIN_DIR="$<TARGET_FILE_DIR:train_fast>")

  # run_experiments.py --hosts: runs spread over this host and an sshd on a loopback port.
  catkin_add_gtest(test_run_experiments_hosts test/integration/test_run_experiments_hosts.cpp)
  target_link_libraries(test_run_experiments_hosts gtest_main)
  add_dependencies(test_run_experiments_hosts learner simulator evaluator pd_follower)
  target_include_directories(test_run_experiments_hosts PRIVATE test/support)
  target_compile_definitions(test_run_experiments_hosts PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # train.launch (lockstep, over ROS) and train_fast give the same table for the same seed.
  catkin_add_gtest(test_train_equivalence test/integration/test_train_equivalence.cpp)
  target_link_libraries(test_train_equivalence gtest_main)
  add_dependencies(test_train_equivalence learner simulator train_fast)
  target_compile_definitions(test_train_equivalence PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TRAIN_FAST_PATH="$<TARGET_FILE:train_fast>")

  # train.launch nodelet:=true: the end-to-end checks of train_end_to_end.test on the nodelets; the
  # same table as separate nodes and train_fast; the launch's end and a failing learner nodelet.
  add_rostest(test/integration/train_nodelet.test DEPENDENCIES test_train_end_to_end wallfollow_rl_nodelets)
  catkin_add_gtest(test_train_nodelet test/integration/test_train_nodelet.cpp)
  target_link_libraries(test_train_nodelet gtest_main)
  add_dependencies(test_train_nodelet learner simulator train_fast wallfollow_rl_nodelets)
  catkin_add_gtest(test_loop_group test/unit/test_loop_group.cpp)
  target_link_libraries(test_loop_group wallfollow_rl_nodelets gtest_main)
  target_compile_definitions(test_train_nodelet PRIVATE WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TRAIN_FAST_PATH="$<TARGET_FILE:train_fast>")

  # ---- end evaluation tests ----
  # ---- rosbag tests ----
  catkin_add_gtest(test_offline_learner test/unit/test_offline_learner.cpp)
  target_link_libraries(test_offline_learner wallfollow_rl_strategies gtest_main)
  catkin_add_gtest(test_recorded_actions test/unit/test_recorded_actions.cpp)
  target_link_libraries(test_recorded_actions wallfollow_rl_core gtest_main)
  # Records a lockstep training run and a run-mode run, checks the bags, plays one back into evaluate.
  add_rostest(test/integration/bag_record_play.test DEPENDENCIES learner simulator learn_from_bag bag_recorder)
  # The verdict on a recording, and full-speed lockstep recordings checked message by message.
  catkin_add_gtest(test_record_check test/unit/test_record_check.cpp)
  target_link_libraries(test_record_check wallfollow_rl_core gtest_main)
  add_rostest(test/integration/record_lossless.test DEPENDENCIES learner simulator bag_recorder evaluator)
  # A user's own strategy plugin (test/fixtures/user_strategy, a package exporting to wallfollow_rl)
  # trains with train_fast and learn_from_bag; without ROS both fall back to the built-ins.
  add_library(wallfollow_rl_test_user_strategy EXCLUDE_FROM_ALL test/fixtures/user_strategy/src/counting_q.cpp)
  target_link_libraries(wallfollow_rl_test_user_strategy wallfollow_rl_core ${catkin_LIBRARIES})
  catkin_add_gtest(test_user_strategy test/integration/test_user_strategy.cpp)
  add_dependencies(test_user_strategy ${PROJECT_NAME}_generate_messages_cpp wallfollow_rl_test_user_strategy
                   train_fast learn_from_bag)
  target_link_libraries(test_user_strategy wallfollow_rl_core ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_user_strategy PRIVATE TRAIN_FAST_PATH="$<TARGET_FILE:train_fast>"
                             LEARN_FROM_BAG_PATH="$<TARGET_FILE:learn_from_bag>"
                             WALLFOLLOW_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/test/fixtures"
                             WALLFOLLOW_RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # ---- end rosbag tests ----
endif()
