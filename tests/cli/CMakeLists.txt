# Command-line and cross-reader tests (see tests/cli/*.sh). Each script takes the
# terrace binary and the source tree, works in its own mktemp -d folder, prints what
# it checks and ends with "NAME: N passed, N failed".
#   cd build/release && ctest -R cli_ --output-on-failure
find_program(TERRACE_BASH bash REQUIRED)

# terrace_cli_test(NAME SCRIPT TIMEOUT [GCC_ONLY] [PROCESSORS N]): GCC_ONLY tests judge what
# no sanitizer would change (git worktrees, Slurm, Chromium, the exit-code table, ddmin's
# search), and run in the gcc build only.
function(terrace_cli_test name script timeout)
  cmake_parse_arguments(C "GCC_ONLY" "" "" ${ARGN})
  if(C_GCC_ONLY AND TERRACE_SANITIZE)
    return()
  endif()
  add_test(NAME ${name}
           COMMAND ${TERRACE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:terrace> ${PROJECT_SOURCE_DIR})
  if(TERRACE_SANITIZE)
    math(EXPR timeout "${timeout} * 4")  # every terrace process starts and runs under ASan + UBSan
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS cli ${C_UNPARSED_ARGUMENTS})
endfunction()

# Truncation, bit-flip, format-version and not-a-log sweeps (~30 s on 2 cores; runs its
# commands in parallel, so it asks ctest for both processors).
terrace_cli_test(cli_bad_logs bad_logs.sh 180 PROCESSORS 2)
if(TERRACE_SANITIZE)
  set_tests_properties(cli_bad_logs PROPERTIES ENVIRONMENT TERRACE_SWEEP_STEP=3)
endif()
terrace_cli_test(cli_sigkill sigkill.sh 90)
# Runs its cases two at a time.
terrace_cli_test(cli_campaign campaign.sh 240 PROCESSORS 2)
# Starts a one-node Slurm (munged, slurmctld, slurmd) and stops it; 77 = skipped where it cannot.
terrace_cli_test(cli_slurm slurm.sh 300 GCC_ONLY)
if(TEST cli_slurm)
  set_tests_properties(cli_slurm PROPERTIES SKIP_RETURN_CODE 77)
endif()
terrace_cli_test(cli_exit_codes exit_codes.sh 60)
# Every subcommand through every exit code it can give (the README's table).
terrace_cli_test(cli_exit_table exit_table.sh 240 GCC_ONLY)
terrace_cli_test(cli_check check.sh 180)
# Needs node + npm; installs tests/js's locked packages (npm ci) when they are missing.
terrace_cli_test(cli_mcap_core mcap_core.sh 360)
# Logs rewritten by @mcap/core with one byte flipped, a message dropped, two swapped: every judging command exits 3.
terrace_cli_test(cli_integrity integrity.sh 300)
# Both install tests/js's packages (npm ci) when they are missing: never at once.
set_tests_properties(cli_mcap_core cli_integrity PROPERTIES RESOURCE_LOCK tests_js_node_modules)
terrace_cli_test(cli_report report.sh 240 GCC_ONLY)
# Builds the probed commits of a throw-away repository whose stand-in project builds in seconds.
terrace_cli_test(cli_bisect bisect.sh 180 GCC_ONLY)
terrace_cli_test(cli_minimize minimize.sh 240 GCC_ONLY)
# The push that fells the standing robot, found by bisection and bracketed by two direct runs.
terrace_cli_test(cli_margin margin.sh 240 GCC_ONLY)
# The push that fells the standing robot, found by DIRECT-L within a budget of 10 and minimized.
terrace_cli_test(cli_falsify falsify.sh 240 GCC_ONLY)
