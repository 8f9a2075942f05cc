# The bad-input corpus (cases.txt, cases/): every case runs the tsunagi executable under
# mpirun and checks exit code, message (once, on any number of ranks), no leftovers, no crash.
foreach(n 1 2)
  add_test(NAME bad_input.np${n}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_input.py ${n})
  set_tests_properties(bad_input.np${n} PROPERTIES
                       LABELS bad_input
                       PROCESSORS ${n}
                       TIMEOUT 300
                       ENVIRONMENT "${TSUNAGI_TEST_ENV}"
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       FAIL_REGULAR_EXPRESSION "[0-9]+ passed, [1-9][0-9]* failed")
endforeach()
