# core/hand: the kinematic hand from URDF (urdfdom): forward kinematics,
# Jacobians, IK, joint torques. No Qt in trigrasp_hand; the *.hand.json
# reader is trigrasp_hand_file (QtCore's JSON), its header Qt-free.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# urdfdom reads XML with TinyXML; the hand asks it for the joints' file order.
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
add_library(trigrasp_hand STATIC
  HandTypes.h HandModel.h HandKinematics.cpp HandUrdf.cpp UrdfText.h UrdfText.cpp
  HandIk.h HandIk.cpp HandFrame.h HandFrame.cpp
)
target_include_directories(trigrasp_hand PUBLIC ${PROJECT_SOURCE_DIR}/core)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(trigrasp_hand PRIVATE -fno-math-errno)
endif()
target_link_libraries(trigrasp_hand PUBLIC trigrasp_grasp Eigen3::Eigen PRIVATE trigrasp_options PkgConfig::URDFDOM ${TINYXML_LIBRARY})

add_library(trigrasp_hand_file STATIC HandFile.h HandFile.cpp)
target_link_libraries(trigrasp_hand_file PUBLIC trigrasp_hand PRIVATE trigrasp_options trigrasp_json Qt6::Core)
