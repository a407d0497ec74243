glc_folder_library(glc_reference LINK glm::glm)
