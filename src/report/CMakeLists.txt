bi_add_module(report
  SOURCES mission_json.cpp csv.cpp svg_chart.cpp html_report.cpp outputs.cpp as_built_report.cpp
  DEPS core geometry bridge planning mission sim
  PUBLIC_LIBS nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt)
