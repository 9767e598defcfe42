# hw: wire codec (no Qt), serial link, session, teleoperation, simulator.

# The codec: pure C++, shared by the host, the simulator and the fuzzer.
add_library(trigrasp_hw_codec STATIC
  codec/Cobs.h codec/Cobs.cpp
  codec/Crc16.h codec/Crc16.cpp codec/CrcTable.h
  codec/Messages.h codec/Messages.cpp
  codec/Wire.h codec/Wire.cpp
  codec/FrameDecoder.h codec/FrameDecoder.cpp
  codec/SeqTracker.h codec/Throughput.h codec/ForceLimit.h codec/GapHistogram.h
)
target_include_directories(trigrasp_hw_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trigrasp_hw_codec PRIVATE trigrasp_options)

# DYNAMIXEL Protocol 2.0: packets, stream decoder, X-series facts (no Qt).
add_library(trigrasp_dxl_codec STATIC
  dynamixel/Crc.h dynamixel/Crc.cpp
  dynamixel/Packet.h dynamixel/Packet.cpp
  dynamixel/PacketDecoder.h dynamixel/PacketDecoder.cpp
  dynamixel/StatusError.h dynamixel/StatusError.cpp
  dynamixel/ControlTable.h dynamixel/ControlTable.cpp
)
target_include_directories(trigrasp_dxl_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trigrasp_dxl_codec PRIVATE trigrasp_options)

# The simulated hand: POSIX only, no Qt.
add_library(trigrasp_handsim_model STATIC
  sim/RigidMotion.h sim/RigidMotion.cpp
  sim/HandModel.h sim/HandModel.cpp
  sim/SimOptions.h sim/SimOptions.cpp
  sim/SimPort.h sim/SimPort.cpp
  sim/SimProcess.h sim/SimProcess.cpp
)
target_link_libraries(trigrasp_handsim_model PUBLIC trigrasp_hw_codec PRIVATE trigrasp_options)
add_executable(trigrasp-handsim sim/handsim_main.cpp)
target_link_libraries(trigrasp-handsim PRIVATE trigrasp_handsim_model trigrasp_options)

# The simulated DYNAMIXEL servo bus: POSIX only, no Qt.
add_library(trigrasp_dxlsim_model STATIC
  dxlsim/ServoBus.h dxlsim/ServoBus.cpp
  dxlsim/DxlSimOptions.h dxlsim/DxlSimOptions.cpp
)
target_link_libraries(trigrasp_dxlsim_model PUBLIC trigrasp_dxl_codec PRIVATE trigrasp_options)
add_executable(trigrasp-dxlsim dxlsim/dxlsim_main.cpp)
target_link_libraries(trigrasp-dxlsim PRIVATE trigrasp_dxlsim_model trigrasp_handsim_model trigrasp_options)

# The host side: serial link and session (QtCore, QtSerialPort; no widgets).
add_library(trigrasp_hw STATIC
  link/Clock.h link/LinkStats.h
  link/CommandSource.h link/CommandSource.cpp
  link/TtyPort.h link/TtyPort.cpp link/TtyTermios.cpp
  link/SerialLink.h link/SerialLink.cpp
  link/Session.h link/Session.cpp link/SessionFrames.cpp link/SessionTimers.cpp
  link/LinkBackend.h link/SessionBackend.h link/SessionBackend.cpp
  link/TripleBuffer.h link/LinkSnapshot.h
  link/RealtimePriority.h link/RealtimePriority.cpp
  link/LinkThread.h link/LinkThread.cpp link/LinkWorker.h link/LinkWorker.cpp
  link/LinkReport.h link/LinkReport.cpp
  teleop/TeleopLoad.h teleop/TeleopLoop.h teleop/TeleopLoop.cpp
  teleop/CsvFile.h teleop/CsvFile.cpp teleop/CsvLog.h teleop/CsvLog.cpp
)
target_link_libraries(trigrasp_hw PUBLIC trigrasp_hw_codec trigrasp_grasp Qt6::Core Qt6::SerialPort
  PRIVATE trigrasp_options)

# The DYNAMIXEL backend: bus session over a TtyPort, goals from the grasp (QtCore, QtSerialPort).
add_library(trigrasp_dxl_link STATIC
  dxllink/ServoConfig.h dxllink/ServoKinematics.h
  dxllink/GoalPlanner.h dxllink/GoalPlanner.cpp
  dxllink/DxlPort.h dxllink/DxlPort.cpp
  dxllink/DxlSession.h dxllink/DxlConnect.cpp dxllink/DxlFrames.cpp
  teleop/DxlCsvLog.h teleop/DxlCsvLog.cpp
)
target_link_libraries(trigrasp_dxl_link PUBLIC trigrasp_dxl_codec trigrasp_hw PRIVATE trigrasp_options)

# The DYNAMIXEL backend on the URDF hand: servo channels from the hand file, kinematics (QtCore for its JSON).
add_library(trigrasp_dxl_hand STATIC dxlhand/HandServos.h dxlhand/HandServos.cpp
  dxlhand/DxlBackend.h dxlhand/DxlBackend.cpp)
target_link_libraries(trigrasp_dxl_hand PUBLIC trigrasp_dxl_link trigrasp_hand_file Qt6::Core PRIVATE trigrasp_options)
