/* spotlight: a point light in a cone, cos^beamdistribution across the beam and a smooth edge
 * over the cone's outer conedeltaangle (radians). */
light spotlight(float intensity = 1; color lightcolor = 1;
                point from = point "shader" (0, 0, 0); point to = point "shader" (0, 0, 1);
                float coneangle = radians(30), conedeltaangle = radians(5), beamdistribution = 2)
{
  uniform vector A = normalize(to - from);
  uniform float cosouter = cos(coneangle), cosinner = cos(coneangle - conedeltaangle);
  illuminate(from, A, coneangle) {
    float cosangle = (L . A) / length(L);
    float falloff = pow(cosangle, beamdistribution) * smoothstep(cosouter, cosinner, cosangle);
    Cl = intensity * lightcolor * (falloff / (L . L));
  }
}
