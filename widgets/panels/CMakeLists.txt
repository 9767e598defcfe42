# widgets/panels: the workbench's panels around the viewport (parameters,
# results, matrices, plots, classroom step-through).
add_library(trigrasp_panels STATIC
  Format.h Format.cpp
  NumberField.h NumberField.cpp
  ParametersPanel.h ParametersPanel.cpp
  ResultsPanel.h ResultsPanel.cpp
  JointsPanel.h JointsPanel.cpp HandReport.h HandReport.cpp HandStep.h HandStep.cpp
  MatricesView.h MatricesView.cpp
  SolutionHistory.h SolutionHistory.cpp
  SolutionExport.h SolutionExport.cpp
  PlotsPanel.h PlotsPanel.cpp
  PipelineSteps.h PipelineSteps.cpp
  ClassroomPanel.h ClassroomPanel.cpp
  ComparisonsView.h ComparisonsView.cpp
)
target_include_directories(trigrasp_panels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(trigrasp_panels
  PUBLIC trigrasp_document Qt6::Widgets Qt6::Charts
  PRIVATE trigrasp_options)
