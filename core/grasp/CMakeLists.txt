# core/grasp: the math of docs/algorithm.md. No Qt here.
add_library(trigrasp_grasp STATIC
  Text.h Text.cpp FailureText.h FailureText.cpp
  GraspTypes.h GraspTracker.h GraspTracker.cpp
  GraspModel.h GraspModel.cpp
  InitialGraspSolver.h InitialGraspProblem.cpp MaxMargin.cpp InitialGraspNlopt.cpp InitialGraspSolver.cpp
  PlaneGrasp.h PlaneGrasp.cpp EqualityExact.h EqualityExact.cpp MaxMarginBarrier.cpp MaxMarginActive.cpp
  FrameModel.h FrameModel.cpp
  ManipulationForceT.h DisplacementT.h ScrewT.h ForceStagesT.h DiagnosticsT.h FastAtan.h
  CountingScalar.h OpCount.h OpCount.cpp
  PaperVariants.h PaperVariants.cpp
  FullOptimum.h FullOptimum.cpp
  PaperReducedT.h
)
target_include_directories(trigrasp_grasp PUBLIC ${PROJECT_SOURCE_DIR}/core)
# Nothing here reads errno: sqrt compiles to one instruction, without the
# library call that would set errno for a negative argument.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(trigrasp_grasp PRIVATE -fno-math-errno)
endif()
target_link_libraries(trigrasp_grasp PUBLIC Eigen3::Eigen PRIVATE trigrasp_options)
if(TARGET NLopt::nlopt_cxx)
  target_link_libraries(trigrasp_grasp PRIVATE NLopt::nlopt_cxx)
else()
  target_link_libraries(trigrasp_grasp PRIVATE NLopt::nlopt)
endif()
