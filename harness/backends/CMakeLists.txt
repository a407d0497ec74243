glc_folder_library(glc_backends LINK glc_reference glc_image PkgConfig::OSMESA OpenGL::EGL OpenGL::OpenGL)
