bipednav_test(NAME bipednav_report_tests
  SOURCES test_statistics.cpp test_summary.cpp test_report_render.cpp
  DEPS bipednav_tools_report
  LABELS unit)
