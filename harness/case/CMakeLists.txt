glc_folder_library(glc_case LINK glc_reference yaml-cpp)
