glc_folder_library(glc_scene LINK glm::glm)
