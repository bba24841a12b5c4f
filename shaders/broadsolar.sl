/* broadsolar: light from infinitely far through every direction within coneangle (radians) of
 * to - from, PRMan's "broad solar light"; with coneangle 0 it is distantlight. solar() reads a
 * cone of PI or more as BMRT did, light along the axis alone (the thesis sun's solar(sol, PI)),
 * so a wider cone is held just under PI: every direction, as PRMan reads it. */
light broadsolar(float intensity = 1; color lightcolor = 1;
                 point from = point "shader" (0, 0, 0); point to = point "shader" (0, 0, 1);
                 float coneangle = radians(30))
{
  solar(to - from, min(coneangle, PI * 0.999998))
    Cl = intensity * lightcolor;
}
