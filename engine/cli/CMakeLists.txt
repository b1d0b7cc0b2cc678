# The `apo` executable: main.cpp, the shared plumbing, and one *_command.cpp file per subcommand.
file(GLOB APO_COMMAND_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp")
add_executable(apo main.cpp command.cpp ${APO_COMMAND_SOURCES})
target_compile_definitions(apo PRIVATE
  APO_SOURCE_KB_DIR="${APO_SOURCE_KB_DIR}" APO_INSTALL_KB_DIR="${APO_INSTALL_KB_DIR}")
target_include_directories(apo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(apo PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(module IN LISTS APO_MODULES)
  if(TARGET apo_${module})
    target_link_libraries(apo PRIVATE apo::${module})
  endif()
endforeach()
apo_warnings(apo)
install(TARGETS apo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
