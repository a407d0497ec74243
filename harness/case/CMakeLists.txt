# The loader knows backends only as the names it is given (scene/backend_names.h).
glc_folder_library(glc_case LINK glc_scene glc_text yaml-cpp TEST_LINK glc_backends)
