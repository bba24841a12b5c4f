/* depthcue: a linear blend toward the background over the camera depth range (depth() is 0 at
 * the near and 1 at the far clipping plane). */
volume depthcue(float mindistance = 0, maxdistance = 1; color background = 0)
{
  float range = maxdistance - mindistance;
  float d = range > 0 ? clamp((depth(P) - mindistance) / range, 0, 1) : step(mindistance, depth(P));
  Ci = mix(Ci, background, d);
  Oi = mix(Oi, color(1, 1, 1), d);
}
