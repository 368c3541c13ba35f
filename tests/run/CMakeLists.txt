mjrescue_test(run scenario_run_test LIBS mjrescue_run)
mjrescue_test(run range_sweep_test LIBS mjrescue_run)
