# training: dataset generation (dataset/); the cascade trainer will sit beside it.
add_subdirectory(dataset)
