/* broadsolar: light from infinitely far through every direction within coneangle (radians) of
 * to - from, PRMan's "broad solar light"; with coneangle 0 it is distantlight. */
light broadsolar(float intensity = 1; color lightcolor = 1;
                 point from = point "shader" (0, 0, 0); point to = point "shader" (0, 0, 1);
                 float coneangle = radians(30))
{
  solar(to - from, coneangle)
    Cl = intensity * lightcolor;
}
