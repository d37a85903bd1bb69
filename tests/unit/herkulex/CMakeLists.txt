# The HerkuleX driver: codec and parser (pure), the mapping, the bus against the emulator, and
# the `herkulex` actuator plugin (loaded from the build tree) against the emulator on a pty.
graspkit_add_gtest(herkulex_codec_test SOURCES codec_test.cpp parser_test.cpp
                   LIBS graspkit::herkulex)
graspkit_add_gtest(herkulex_mapping_test SOURCES mapping_test.cpp LIBS graspkit::herkulex)
graspkit_add_gtest(herkulex_emulator_test SOURCES emulator_test.cpp LIBS graspkit::herkulex)
graspkit_add_gtest(herkulex_actuator_test SOURCES actuator_test.cpp
                   LIBS graspkit::core graspkit::herkulex)
add_dependencies(herkulex_actuator_test graspkit_actuator_herkulex)
graspkit_add_gtest(herkulex_signal_test SOURCES signal_test.cpp
                   LIBS graspkit::core graspkit::herkulex)
add_dependencies(herkulex_signal_test graspkit_actuator_herkulex)
