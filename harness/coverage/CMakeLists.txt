# `glconform coverage`: which GL parameter, mode and boundary value each case reaches.
glc_folder_library(glc_coverage LINK glc_case glc_text)
