mjrescue_test(common file_io_test LIBS mjrescue_common)
