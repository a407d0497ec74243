# `glconform explore`: the scene generator, the differential run, the minimizer and triage.
glc_folder_library(glc_explore LINK glc_isolation glc_builtins glc_report glc_compare glc_case
  glc_image glc_text)
