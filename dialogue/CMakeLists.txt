# libavatara_dialogue: discourse recipes and the conversations they drive (docs/dialogue.md).
# Below Qt and the server: the live-help application, the console and the tests use it alike.
avatara_add_library(avatara_dialogue
  conversation.cpp
  matcher.cpp
  recipes.cpp
  utterance.cpp
)
target_link_libraries(avatara_dialogue PUBLIC avatara_runtime)
