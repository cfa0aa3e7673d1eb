# Reporting (layer 5, report): report.json and report.txt, the limb-direction metric.
target_sources(obc_core PRIVATE
  limb_metric.cpp
  played_frames.cpp
  report.cpp
  report_json.cpp
  report_windows.cpp
)
