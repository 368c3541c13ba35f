# scenes tests
mjrescue_test(scenes robots_config_test LIBS mjrescue_scenes)
mjrescue_test(scenes placement_test LIBS mjrescue_scenes)
mjrescue_test(scenes world_test LIBS mjrescue_scenes mjrescue_sim)
mjrescue_test(scenes scenario_test LIBS mjrescue_scenes)
mjrescue_test(scenes shipped_files_test LIBS mjrescue_scenes mjrescue_sim opencv_imgcodecs)
# Procedural assets and mesh import.
mjrescue_test(scenes asset_factory_test LIBS mjrescue_scenes mjrescue_sim)
mjrescue_test(scenes victim_test LIBS mjrescue_scenes mjrescue_sim)
mjrescue_test(scenes face_texture_test LIBS mjrescue_scenes opencv_imgproc)
mjrescue_test(scenes surface_textures_test LIBS mjrescue_scenes mjrescue_sim)
mjrescue_test(scenes mesh_import_test LIBS mjrescue_scenes mjrescue_sim opencv_imgcodecs)
mjrescue_test(scenes robot_asset_test LIBS mjrescue_scenes)
