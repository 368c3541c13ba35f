mjrescue_test(run scenario_run_test LIBS mjrescue_run)
