# Tests of the thesis scene generator (scenes/thesis): the RIB it writes, read back, and a
# short low-resolution animation rendered with ribrender.
ribfarm_gtest(thesis_tests
  SOURCES ThesisTestSupport.cpp ThesisSceneTest.cpp ThesisRenderTest.cpp
  LIBS ribfarm_thesis_scene ribfarm_state ribfarm_rib PkgConfig::OIIO
  LABELS unit)
add_dependencies(thesis_tests thesis-scene ribtool ribrender)
