/* defaultsurface: what RenderMan shades with when no Surface is given, the squared facing
 * ratio, so that shapes read without any light (Pixar's standard defaultsurface). */
surface defaultsurface(float Kd = 0.8, Ka = 0.2)
{
  float facing = N . normalize(I);
  Oi = Os;
  Ci = Os * Cs * (Ka + Kd * facing * facing);
}
