add_subdirectory(dataset)
add_subdirectory(cascade)
