# core/grasp: the math of ALGORITHM.md. No Qt here.
add_library(trigrasp_grasp INTERFACE)
target_include_directories(trigrasp_grasp INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(trigrasp_grasp INTERFACE Eigen3::Eigen)
