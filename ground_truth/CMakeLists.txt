glc_folder_library(glc_ground_truth LINK glc_reference glc_scene glm::glm)
