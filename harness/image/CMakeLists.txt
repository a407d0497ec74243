glc_folder_library(glc_image LINK glc_reference PkgConfig::OIIO)
