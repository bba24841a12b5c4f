# libribfarm_atmosphere: optical depth and transmittance of the thesis atmosphere (the
# listings' forms, the exact integral, error-controlled and Gauss-Legendre quadrature, the
# radial model), long-double references, and the image metrics of the accuracy report.
add_library(ribfarm_atmosphere STATIC
  BoundedStepQuadrature.cpp
  ColorDifference.cpp
  GaussLegendre.cpp
  Reference.cpp
  ShaderParameters.cpp
  SkyOpticalDepth.cpp
)
ribfarm_warnings(ribfarm_atmosphere)
