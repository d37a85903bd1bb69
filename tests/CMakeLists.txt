add_subdirectory(fixtures/plugins)
add_subdirectory(unit/loader)
add_subdirectory(unit/config)
add_subdirectory(integration)
