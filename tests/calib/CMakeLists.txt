amtcal_add_gtest(test_calib LABEL calib
  SOURCES test_sil_coupling.cpp
  LIBS amtcal::calib)

# The executable answers --help and --version and rejects unknown subcommands.
add_test(NAME amtcal_calib_version COMMAND amtcal-calib --version)
set_tests_properties(amtcal_calib_version PROPERTIES LABELS calib PASS_REGULAR_EXPRESSION "amtcal-calib ${PROJECT_VERSION}")
add_test(NAME amtcal_calib_rejects_unknown_subcommand COMMAND amtcal-calib no-such-command)
set_tests_properties(amtcal_calib_rejects_unknown_subcommand PROPERTIES LABELS calib WILL_FAIL TRUE)
