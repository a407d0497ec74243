# The loader checks backend names in `expect:` against the backend registry.
glc_folder_library(glc_case LINK glc_reference glc_backends glc_text yaml-cpp)
