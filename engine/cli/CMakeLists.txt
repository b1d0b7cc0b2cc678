# The command's plumbing (engine/cli/command.cpp: registration, shared options, where the knowledge base
# is found), a library of its own so that the classify fuzz target links the same object as `apo`.
add_library(apo_command STATIC command.cpp terminal_progress.cpp)
target_compile_definitions(apo_command PRIVATE
  APO_SOURCE_KB_DIR="${APO_SOURCE_KB_DIR}" APO_INSTALL_KB_DIR="${APO_INSTALL_KB_DIR}")
target_include_directories(apo_command PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apo_command PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(module IN LISTS APO_MODULES)
  if(TARGET apo_${module})
    target_link_libraries(apo_command PUBLIC apo::${module})
  endif()
endforeach()
apo_warnings(apo_command)
apo_unity(apo_command)

# The `apo` executable: main.cpp and one *_command.cpp file per subcommand.
file(GLOB APO_COMMAND_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp")
add_executable(apo main.cpp ${APO_COMMAND_SOURCES})
target_link_libraries(apo PRIVATE apo_command)
apo_warnings(apo)
apo_unity(apo)
install(TARGETS apo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
