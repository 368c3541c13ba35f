# sensor: no sources yet; later issues fill it in.
add_library(mjrescue_sensor INTERFACE)
target_link_libraries(mjrescue_sensor INTERFACE mjrescue_sim)
