mjrescue_test(training/cascade features_test LIBS mjrescue_cascade)
