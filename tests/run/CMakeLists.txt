mjrescue_test(run scenario_run_test LIBS mjrescue_run opencv_imgcodecs)
mjrescue_test(run map_recorder_test LIBS mjrescue_run)
mjrescue_test(run object_mapping_test LIBS mjrescue_run)
mjrescue_test(run range_sweep_test LIBS mjrescue_run)
