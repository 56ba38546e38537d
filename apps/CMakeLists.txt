add_subdirectory(avatara)
add_subdirectory(train-visemes)
