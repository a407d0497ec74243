#The built - in state probe(docs / builtin - state.md) : the GL readback links the backends; the
#spec's derivation and the verdict need only the Scene.
glc_folder_library(glc_builtins LINK glc_backends glc_scene glm::glm)
