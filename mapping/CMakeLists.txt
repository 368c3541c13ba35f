# mapping: localisation, tracks and maps built from detections and poses. It holds no
# sources yet; the run layer links it so that its consumers attach below the run.
add_library(mjrescue_mapping INTERFACE)
target_link_libraries(mjrescue_mapping INTERFACE mjrescue_sim)
