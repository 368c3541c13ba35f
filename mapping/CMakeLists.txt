# mapping: no sources yet; later issues fill it in.
add_library(mjrescue_mapping INTERFACE)
target_link_libraries(mjrescue_mapping INTERFACE mjrescue_sim)
