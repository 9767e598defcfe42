# Translations are attached to the GUI targets in app/CMakeLists.txt.
