/* arealight: called at sample points P (normal N) on the light's surface; 1/d^2 and the
   cosine at the emitter. The renderer weights each sample by the light's area over the sample
   count, so the sum estimates what the whole surface sends. */
light arealight(float intensity = 1; color lightcolor = 1)
{
  illuminate(P, N, PI / 2) {
    float d2 = L . L;
    Cl = intensity * lightcolor * ((N . L) / (d2 * sqrt(d2)));
  }
}
