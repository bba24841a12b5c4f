# The Blender add-on (client/blender), headless: the test scene exported, streamed to a farm
# on loopback and its frames checked, and written with motion blur (about 20 s). Skipped,
# saying why, without blender or the Python modules (tests/python finds the interpreter).
ribfarm_pytest(blender_addon ${PROJECT_SOURCE_DIR}/client/blender/tests/test_blender_addon.py unit 300)
