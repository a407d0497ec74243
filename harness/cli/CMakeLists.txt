# Argument parsing and the command table; the products are the folders beside it.
glc_folder_library(glc_cli LINK glc_suite glc_grade glc_bench glc_stability glc_coverage glc_explore glc_view glc_isolation)
target_compile_definitions(glc_cli PRIVATE GLC_VERSION="${PROJECT_VERSION}")
