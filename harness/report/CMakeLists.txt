# yaml-cpp parses results.json back (results_reader.h, for `glconform merge`).
glc_folder_library(glc_report LINK glc_case glc_compare glc_image glc_text yaml-cpp)
