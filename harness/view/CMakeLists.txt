glc_folder_library(glc_view LINK glc_isolation glc_compare glc_case glfw)
