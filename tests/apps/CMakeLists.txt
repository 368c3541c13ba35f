mjrescue_test(apps render_command_test LIBS mjrescue_sim nlohmann_json::nlohmann_json opencv_imgcodecs)
mjrescue_test(apps run_command_test LIBS mjrescue_sim nlohmann_json::nlohmann_json)
mjrescue_test(apps byte_identity_test)
