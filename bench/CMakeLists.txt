add_subdirectory(dbw)
