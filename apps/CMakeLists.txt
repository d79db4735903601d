add_subdirectory(flotilla)
