add_subdirectory(ira)
