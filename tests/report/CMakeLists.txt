# the analysis report and the questionnaires (docs/report.md "Tests"): each
# case of report_test.sh is one ctest entry, label report
set(HB_REPORT_CASES exp2 exp1 textbook outliers exchange_tables compressed_log questionnaire missing_condition
    subject_without_rows bad_input print installed)
foreach(case ${HB_REPORT_CASES})
  add_test(NAME report.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh ${case} $<TARGET_FILE:hapticboard>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(report.${case} PROPERTIES LABELS report TIMEOUT 600)
endforeach()
