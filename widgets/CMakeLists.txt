# widgets: one library per folder: the 3D viewport (renderer usable
# offscreen), the grasp document, the panels and plots, the hand panel, the
# quality panel, map and grasp search.
add_subdirectory(viewport)
add_subdirectory(document)
add_subdirectory(panels)
add_subdirectory(hand)
add_subdirectory(qualityview)
