mjrescue_test(sensor victim_sensor_test LIBS mjrescue_sensor)
mjrescue_test(sensor laser_test LIBS mjrescue_sensor)
mjrescue_test(sensor odometry_test LIBS mjrescue_sensor)
mjrescue_test(sensor sensor_registry_test LIBS mjrescue_sensor)
