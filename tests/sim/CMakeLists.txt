mjrescue_test(sim model_test LIBS mjrescue_sim)
mjrescue_test(sim renderer_test LIBS mjrescue_sim)
mjrescue_test(sim labels_test LIBS mjrescue_sim)
