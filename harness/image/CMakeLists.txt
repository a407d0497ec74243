glc_folder_library(glc_image LINK glc_scene PkgConfig::OIIO)
