glc_folder_library(glc_isolation LINK glc_builtins glc_backends glc_case glc_image glc_text)
# A program that is neither glconform nor beside glconform-worker (a test program rendering a
# case in-process) finds the worker where this build puts it (default_worker_program()).
target_compile_definitions(glc_isolation PRIVATE
  GLC_BUILT_WORKER="${PROJECT_BINARY_DIR}/glconform-worker")
