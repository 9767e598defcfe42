# Hand suites: URDF reading, kinematics, IK, the per-frame path, bad input.
foreach(suite kinematics ik alloc)
  trigrasp_add_test(tst_hand_${suite} SOURCES tst_hand_${suite}.cpp RandomHand.h HandTestUtil.h LIBS trigrasp_hand LABELS unit)
endforeach()
trigrasp_add_test(tst_hand_files SOURCES tst_hand_files.cpp LIBS trigrasp_hand_file LABELS unit)
trigrasp_add_test(tst_hand_document SOURCES tst_hand_document.cpp LIBS trigrasp_document LABELS unit ENV QT_QPA_PLATFORM=offscreen)
trigrasp_add_test(tst_hand_cli SOURCES tst_hand_cli.cpp LIBS Eigen3::Eigen Qt6::Core LABELS cli)
add_dependencies(tst_hand_cli trigrasp-cli)
