/* fog: exponential absorption along I toward a background colour. */
volume fog(float distance = 1; color background = 0)
{
  float d = distance > 0 ? 1 - exp(-length(I) / distance) : 1;
  Ci = mix(Ci, background, d);
  Oi = mix(Oi, color(1, 1, 1), d);
}
