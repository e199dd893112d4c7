# The report page (issue 14): its layout as unit tests.
ttdyn_add_gtest(unit_report_page unit ${CMAKE_CURRENT_SOURCE_DIR}/layout_test.cpp)
