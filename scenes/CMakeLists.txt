# scenes: no sources yet; later issues fill it in.
add_library(mjrescue_scenes INTERFACE)
target_link_libraries(mjrescue_scenes INTERFACE mjrescue_sim)
