add_subdirectory(dataset)
add_subdirectory(cascade)
add_subdirectory(eval)
