ribfarm_gtest(atmosphere_tests
  SOURCES StabilityTest.cpp ReferenceTest.cpp ThesisListingTest.cpp QuadratureTest.cpp RadialTest.cpp
          ColorDifferenceTest.cpp ShaderParametersTest.cpp ThesisTrapezoidTest.cpp
  LIBS ribfarm_atmosphere)
