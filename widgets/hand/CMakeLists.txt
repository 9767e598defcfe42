# trigrasp_handpanel: the hand link panel (port, baud, rate, connect, stream,
# emergency stop, live link statistics and hand status, follow/drive mode),
# and the banner the 3D view shows while the link is lost.
add_library(trigrasp_handpanel STATIC
  HandPanel.h HandPanel.cpp HandPanelStatus.cpp
  LinkBanner.h LinkBanner.cpp
)
target_include_directories(trigrasp_handpanel PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(trigrasp_handpanel
  PUBLIC trigrasp_hw trigrasp_dxl_hand Qt6::Widgets Qt6::SerialPort
  PRIVATE trigrasp_options)
