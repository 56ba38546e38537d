add_subdirectory(avatara)
