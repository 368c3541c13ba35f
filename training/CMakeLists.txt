# training: dataset generation (dataset/) and the cascade trainer (cascade/).
add_subdirectory(dataset)
add_subdirectory(cascade)
add_subdirectory(eval)
