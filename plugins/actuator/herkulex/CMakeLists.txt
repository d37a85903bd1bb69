# Actuator `herkulex`: runs joint targets on HerkuleX smart servos over a serial port.
graspkit_add_plugin(graspkit_actuator_herkulex SOURCES herkulex_actuator.cpp
                    LIBRARIES graspkit::core graspkit::herkulex)
