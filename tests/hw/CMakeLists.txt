# hw: the wire codec (unit), and the link against the simulator over a pty (hw).
trigrasp_add_test(tst_hw_codec SOURCES tst_hw_codec.cpp LIBS trigrasp_hw_codec LABELS unit hw)
trigrasp_add_test(tst_hw_stream SOURCES tst_hw_stream.cpp LIBS trigrasp_hw_codec LABELS unit hw)
foreach(t tst_hw_session tst_hw_session_recovery tst_hw_session_line)
  trigrasp_add_test(${t} SOURCES ${t}.cpp SimProcess.h FixedSource.h SessionProbe.h SessionHelpers.h
    SimSession.h
    LIBS trigrasp_hw LABELS hw)
  add_dependencies(${t} trigrasp-handsim)
endforeach()
trigrasp_add_test(tst_hw_handsim SOURCES tst_hw_handsim.cpp RawClient.h SimProcess.h
  LIBS trigrasp_hw LABELS hw)
add_dependencies(tst_hw_handsim trigrasp-handsim)
trigrasp_add_test(tst_hw_teleop_alloc SOURCES tst_hw_teleop_alloc.cpp BoxGrasp.h LIBS trigrasp_hw LABELS unit hw)
trigrasp_add_test(tst_hw_teleop SOURCES tst_hw_teleop.cpp BoxGrasp.h SimProcess.h SessionProbe.h
  SimSession.h
  LIBS trigrasp_hw LABELS hw cli)
add_dependencies(tst_hw_teleop trigrasp-handsim trigrasp-cli)
trigrasp_add_test(tst_hw_link_thread SOURCES tst_hw_link_thread.cpp BoxGrasp.h SimProcess.h
  LIBS trigrasp_hw LABELS hw)
add_dependencies(tst_hw_link_thread trigrasp-handsim)
trigrasp_add_test(tst_hw_protocol_doc SOURCES tst_hw_protocol_doc.cpp LIBS trigrasp_hw_codec Qt6::Core LABELS unit hw)
trigrasp_add_test(tst_hw_hand_panel SOURCES tst_hw_hand_panel.cpp BoxGrasp.h SimProcess.h
  LIBS trigrasp_handpanel LABELS hw ENV QT_QPA_PLATFORM=offscreen)
add_dependencies(tst_hw_hand_panel trigrasp-handsim)
trigrasp_add_test(tst_hand_window SOURCES tst_hand_window.cpp SimProcess.h
  LIBS trigrasp_workbench LABELS gui hw)
add_dependencies(tst_hand_window trigrasp-handsim trigrasp)
trigrasp_add_test(tst_hw_dxl_codec SOURCES tst_hw_dxl_codec.cpp LIBS trigrasp_dxl_codec LABELS unit hw)
trigrasp_add_test(tst_hw_dxl_servobus SOURCES tst_hw_dxl_servobus.cpp LIBS trigrasp_dxlsim_model LABELS unit hw)
trigrasp_add_test(tst_hw_dxl_session SOURCES tst_hw_dxl_session.cpp ToyHand.h BoxGrasp.h SimProcess.h
  ServoSetupChecks.h
  LIBS trigrasp_dxl_link LABELS hw)
add_dependencies(tst_hw_dxl_session trigrasp-dxlsim)
trigrasp_add_test(tst_hw_dxl_panel SOURCES tst_hw_dxl_panel.cpp BoxGrasp.h SimProcess.h
  ServoSetupChecks.h
  LIBS trigrasp_handpanel LABELS hw ENV QT_QPA_PLATFORM=offscreen)
add_dependencies(tst_hw_dxl_panel trigrasp-dxlsim)
trigrasp_add_test(tst_hw_dxl_cli SOURCES tst_hw_dxl_cli.cpp SimProcess.h ServoSetupChecks.h LIBS Qt6::Core LABELS hw cli)
add_dependencies(tst_hw_dxl_cli trigrasp-dxlsim trigrasp-cli)
