# `bipednav report`: statistics (Wilson, McNemar), the summary of a sweep's runs, its JSON,
# Markdown and HTML forms, and the data for the matplotlib plot script (plot_report.py, installed
# into the data folder by the top-level CMakeLists.txt).
bipednav_library(NAME bipednav_tools_report
  SOURCES
    plot_data.cpp
    render_html.cpp
    render_markdown.cpp
    report_sections.cpp
    run_row.cpp
    statistics.cpp
    summary.cpp
    summary_json.cpp
  DEPS bipednav_tools_sweep bipednav_sim_reachability bipednav_sim_record nlohmann_json::nlohmann_json)
