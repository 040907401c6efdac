# The `hbf` executable: the workbench GUI by default, headless sub-commands (docs/cli.md).
set(CMAKE_AUTOMOC ON)

add_executable(hbf
  main.cpp
  Cli.cpp
  Cli.h
  Commands.cpp
  Commands.h
  PlanCommand.cpp
  ProgressLine.cpp
  ProgressLine.h
  ValidateCommand.cpp
  BenchCommand.cpp
)
target_link_libraries(hbf PRIVATE hbf_core Qt6::Core)
if(HBF_BUILD_GUI)
  target_sources(hbf PRIVATE GuiCommand.cpp)
  target_sources(hbf PRIVATE RenderCommand.cpp)
  target_sources(hbf PRIVATE PlotCommand.cpp)
  target_link_libraries(hbf PRIVATE hbf_widgets)
  target_compile_definitions(hbf PRIVATE HBF_WITH_GUI=1)
endif()
hbf_set_warnings(hbf)
install(TARGETS hbf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
