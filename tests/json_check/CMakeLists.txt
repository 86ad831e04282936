# evtol_json_check FILE CHECK...: what the command-line tests read the app's JSON files with
# (json_check.cpp says the checks), and its own tests on a sample.
add_executable(evtol_json_check json_check.cpp)
target_link_libraries(evtol_json_check PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(evtol_json_check PRIVATE cxx_std_20)
evtol_warnings(evtol_json_check)
set(_sample ${CMAKE_CURRENT_SOURCE_DIR}/sample.json)
add_test(NAME "json check: bounds, values, null and strings pass"
         COMMAND evtol_json_check ${_sample} status==diverged failed_step==1 rate==null renumbered==true
                 mass_relative_change<=1e-13 inner/steps_at_absolute_floor>=1 inner/worst_final_residual==1
                 interfaces/0/closure_error_child_side/area<=1e-12 interfaces/1/child==cylinder
                 "message==dt <= 0.1")
# A failure names the file, the check and what it found; each of several is reported.
add_test(NAME "json check: a value past its bound fails naming the file and path"
         COMMAND evtol_json_check ${_sample} interfaces/1/closure_error_child_side/area<=1e-12 status==completed)
set_tests_properties("json check: a value past its bound fails naming the file and path" PROPERTIES
                     PASS_REGULAR_EXPRESSION "sample\\.json: interfaces/1/closure_error_child_side/area<=1e-12: interfaces/1/closure_error_child_side/area = 0\\.002, expected \\|value\\| <= 1e-12\n.*sample\\.json: status==completed: status = \"diverged\", expected \"completed\"")
add_test(NAME "json check: a missing key fails naming where the path ends"
         COMMAND evtol_json_check ${_sample} inner/no_such_key>=0)
set_tests_properties("json check: a missing key fails naming where the path ends" PROPERTIES
                     PASS_REGULAR_EXPRESSION "sample\\.json: inner/no_such_key>=0: no key 'no_such_key' in the object at 'inner'")
add_test(NAME "json check: a null is not a number" COMMAND evtol_json_check ${_sample} rate>=0)
set_tests_properties("json check: a null is not a number" PROPERTIES
                     PASS_REGULAR_EXPRESSION "rate = null, expected a number")
add_test(NAME "json check: the exit code says a check failed" COMMAND evtol_json_check ${_sample} failed_step==2)
set_tests_properties("json check: the exit code says a check failed" PROPERTIES WILL_FAIL TRUE)
# --agree: the same figure in several files, within a relative tolerance.
add_test(NAME "json check: figures that agree within the tolerance pass"
         COMMAND evtol_json_check --agree inner/worst_final_residual 0.01 ${_sample} ${_sample})
add_test(NAME "json check: figures that disagree fail naming the spread"
         COMMAND evtol_json_check --agree interfaces/1/closure_error_child_side/area 0.5 ${_sample}
                 ${CMAKE_CURRENT_SOURCE_DIR}/sample_other.json)
set_tests_properties("json check: figures that disagree fail naming the spread" PROPERTIES
                     PASS_REGULAR_EXPRESSION "interfaces/1/closure_error_child_side/area differs by 0\\.75 of its largest value, expected at most 0\\.5")
set_tests_properties("json check: figures that agree within the tolerance pass"
                     "json check: figures that disagree fail naming the spread" PROPERTIES LABELS unit)
set_tests_properties("json check: bounds, values, null and strings pass"
                     "json check: a value past its bound fails naming the file and path"
                     "json check: a missing key fails naming where the path ends" "json check: a null is not a number"
                     "json check: the exit code says a check failed" PROPERTIES LABELS unit)
