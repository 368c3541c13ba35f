# training: no sources yet; later issues fill it in.
add_library(mjrescue_training INTERFACE)
target_link_libraries(mjrescue_training INTERFACE mjrescue_sim)
