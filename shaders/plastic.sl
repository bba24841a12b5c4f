/* plastic: diffuse in the surface colour plus a highlight in the specular colour (RISpec 3.2
 * appendix A). The highlight's exponent is 8 / roughness, as BMRT and PRMan evaluate it. */
surface plastic(float Ka = 1, Kd = 0.5, Ks = 0.5, roughness = 0.1; color specularcolor = 1)
{
  normal Nf = faceforward(N, I);
  vector V = -normalize(I);
  Oi = Os;
  Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf)) + specularcolor * Ks * specular(Nf, V, roughness));
}
