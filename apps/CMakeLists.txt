add_subdirectory(avatara)
add_subdirectory(live-help)
add_subdirectory(train-visemes)
