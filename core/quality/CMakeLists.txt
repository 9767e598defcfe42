# core/quality: grasp-quality measures and grasp synthesis (docs/quality.md).
# No Qt here. Qhull's reentrant library (Debian libqhull-dev) for the 6-D hulls.
add_library(trigrasp_quality STATIC
  QualityTypes.h FrictionCone.h FrictionCone.cpp
  WrenchHull.h WrenchHull.cpp WrenchSpace.h WrenchSpace.cpp MinkowskiEpsilon.h MinkowskiEpsilon.cpp UnionEpsilon.h UnionEpsilon.cpp
  HoldingMeasure.h HoldingMeasure.cpp Measure.h Measure.cpp RobustQuality.h RobustQuality.cpp
  SurfaceSamples.h SurfaceSamples.cpp DirectionBound.h DirectionBound.cpp
  GraspPool.h GraspPool.cpp Synthesis.h Synthesis.cpp SynthesisSearch.h SynthesisSearch.cpp
  PolygonCorners.h
)
target_include_directories(trigrasp_quality PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(trigrasp_quality PUBLIC trigrasp_grasp Eigen3::Eigen
  PRIVATE trigrasp_options Qhull::qhull_r Threads::Threads)
