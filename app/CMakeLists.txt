# trigrasp-cli: every app/cli/cmd_*.cpp is one subcommand that registers itself.
file(GLOB TRIGRASP_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cpp)
add_executable(trigrasp-cli cli/main.cpp cli/Command.h cli/CliJson.h cli/CliOptions.h cli/CliOptions.cpp
  cli/QualityReport.h cli/QualityReport.cpp ${TRIGRASP_CLI_COMMANDS})
target_include_directories(trigrasp-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(trigrasp-cli PRIVATE trigrasp_options trigrasp_scene trigrasp_problem trigrasp_json trigrasp_grasp
  trigrasp_hand_file trigrasp_hw trigrasp_dxl_hand trigrasp_quality trigrasp_scene_quality Qt6::Core)
target_sources(trigrasp-cli PRIVATE cli/TeleopDynamixel.h cli/TeleopDynamixel.cpp
  cli/TeleopOptions.h cli/TeleopOptions.cpp)

add_subdirectory(gui)
