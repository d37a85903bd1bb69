# Actuator `sim`: executes joint targets on the simulated hand and object (core/simulation).
graspkit_add_plugin(graspkit_actuator_sim SOURCES sim_actuator.cpp LIBRARIES graspkit::core)
