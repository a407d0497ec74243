glc_folder_library(glc_compare LINK glc_image)
